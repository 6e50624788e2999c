"""sph.stokes_sphere_reference: the steady Stokes flow of a dense sphere in a closed cube by finite
elements, the independent reference for the 3D Stokes-integrator sphere (cases/sphere_stokes_3d.yaml).

The set-up: a cube of side L with no-slip walls, one viscosity mu, and the sphere's negative buoyancy
as a body force per unit volume f = (0, 0, -drho g) inside the sphere of radius R at the cube's centre.
Inertia is neglected:

    -mu lap(u) + grad(p) = f,   div(u) = 0 in the cube,   u = 0 on its walls.

Scaled by L and by drho g L^2 / mu it is one problem for every viscosity. The sphere at the centre makes
the flow symmetric under x -> -x, y -> -y (mirror planes through the centre) and, by linearity, under
z -> -z with the force reversed, so u_z and p are even/odd in z and u_x, u_y odd in z. Only the eighth
[0, 1/2]^3 (coordinates from the centre, in units of L) is solved: u = 0 on its three wall faces;
on x = 0: u_x = 0 and d(u_y, u_z)/dx = 0; on y = 0: u_y = 0 and d(u_x, u_z)/dy = 0; on the mid-plane
z = 0: u_x = u_y = 0 and d u_z/dz - p = 0 (u_z even, p odd), each the natural condition of the
Laplacian form (grad u - p I) . n = 0 on the free components. Elements: Taylor-Hood, P2 velocity and P1
pressure on tetrahedra (Taylor & Hood 1973); the mesh is the cube split into n^3 cells of 6 tetrahedra,
refined again in the tetrahedra that the sphere's surface crosses (the force jumps there), and the force
is scaled so that its total is the exact sphere's (normalised_sphere_force); the sparse system is solved
directly (scipy). The test (python/tests/test_stokes_sphere_reference.py) recovers an
exact Stokes solution of the same symmetry at the order of the elements.

Printed, in units of drho g R^2 / mu and in m/s: the sphere's mean vertical velocity (its volume mean,
the speed at which a fluid sphere translates), the velocity at its centre and the largest speed. For
comparison: an unbounded fluid sphere of the same viscosity sinks at the Hadamard-Rybczynski speed
U = (2/3) (drho g R^2 / mu) (mu + mu') / (2 mu + 3 mu') = 4/15 (mu' = mu), its centre at (1/3) drho g R^2
/ mu (the Oseen integral of a uniform force over a ball), so the walls' slowing is the ratio.

usage: python3 -m sph.stokes_sphere_reference [--cells N] [--edge-refine K] [--grading Q] [--length L] [--radius R]
           [--drho DRHO] [--g G] [--viscosity MU] [--points SNAPSHOT.h5 | --lattice N] [--out FIELD.npz]
--points with --out writes the FE velocity (m/s) at the fluid particles of an SPH snapshot of the
scene (x, y, z, u, v, w, the particles' ids and material), for sph.compare_stokes_sphere; --lattice N
instead at the N^3 lattice of the scene's t = 0 fluid (ids -1: matched by position).
"""
import argparse
import sys
import time

import numpy as np

try:
    import skfem as fem
    from skfem.helpers import ddot, div, dot, grad
    from scipy.sparse import bmat
except ImportError as exc:  # the caller (a test) decides whether that is a skip
    fem = None
    IMPORT_ERROR = exc

HADAMARD_RYBCZYNSKI_EQUAL = 4.0 / 15.0  # U mu / (drho g R^2), equal viscosities, unbounded
UNBOUNDED_CENTRE = 1.0 / 3.0  # the centre's speed, same units


def eighth_mesh(cells, edge_refine, radius, grading=1.0):
    """[0, 1/2]^3 in cells^3 boxes of 6 tetrahedra (the planes at 0.5 (k / cells)^grading: graded towards
    the sphere for grading > 1), refined `edge_refine` times more in the tetrahedra that the sphere
    |x| = radius crosses (a vertex within one element size of the surface on each side)."""
    line = 0.5 * np.linspace(0.0, 1.0, cells + 1) ** grading
    mesh = fem.MeshTet.init_tensor(line, line, line)
    for _ in range(edge_refine):
        r = np.sqrt((mesh.p[:, mesh.t] ** 2).sum(axis=0))  # 4 x ntet vertex radii
        edges = mesh.p[:, mesh.t] - np.roll(mesh.p[:, mesh.t], 1, axis=1)
        size = np.sqrt((edges**2).sum(axis=0)).max(axis=0)
        crossing = (r.min(axis=0) < radius + size) & (r.max(axis=0) > radius - size)
        mesh = mesh.refined(np.nonzero(crossing)[0])
    return mesh


def sphere_force(radius):
    """f(x) = (0, 0, -1) inside the sphere (the buoyancy scaled by drho g)."""

    def force(x):
        inside = (x[0] ** 2 + x[1] ** 2 + x[2] ** 2 < radius**2).astype(float)
        return np.array([np.zeros_like(inside), np.zeros_like(inside), -inside])

    return force


def symmetry_dofs(basis_u):
    """The Dirichlet velocity dofs of the eighth: all components on the wall faces (coordinate 1/2),
    the normal one on x = 0 and y = 0, the two horizontal ones on z = 0."""
    tol = 1e-12
    walls = basis_u.get_dofs(lambda x: (x[0] > 0.5 - tol) | (x[1] > 0.5 - tol) | (x[2] > 0.5 - tol)).all()
    on_x = basis_u.get_dofs(lambda x: x[0] < tol).all("u^1")
    on_y = basis_u.get_dofs(lambda x: x[1] < tol).all("u^2")
    on_z = basis_u.get_dofs(lambda x: x[2] < tol)
    on_z = np.concatenate([on_z.all("u^1"), on_z.all("u^2")])
    return np.unique(np.concatenate([walls, on_x, on_y, on_z]))


def quadrature_volume(basis, radius):
    """The volume of the sphere's eighth as the quadrature of `basis` sees it (the indicator at its points)."""
    x = basis.global_coordinates().value
    return float((((x**2).sum(axis=0) < radius**2) * basis.dx).sum())


def normalised_sphere_force(basis, radius):
    """sphere_force scaled by the exact volume over the quadrature's, so the total buoyancy is exact: the
    quadrature of the indicator on the elements that the surface cuts misses ~1 % of the volume on the
    meshes used here, an error of the force's total that would otherwise pass straight into the speed."""
    factor = (np.pi / 6.0 * radius**3) / quadrature_volume(basis, radius)
    plain = sphere_force(radius)
    return lambda x: factor * plain(x)


def exact_total_sphere_force(radius):
    """The argument for solve_taylor_hood's `force` that makes it use normalised_sphere_force."""

    def make(basis):
        return normalised_sphere_force(basis, radius)

    make.needs_basis = True
    return make


def solve_taylor_hood(mesh, force, intorder=6, prescribed=None):
    """-lap(u) + grad(p) = force, div u = 0 on the eighth with the conditions of symmetry_dofs (the
    Dirichlet values from `prescribed(x)`, a 3 x n array function, or 0). `force` may also be a function
    of the velocity basis that returns the force function (normalised_sphere_force). Returns the velocity basis and
    coefficients and the pressure basis and coefficients."""
    basis_u = fem.Basis(mesh, fem.ElementVector(fem.ElementTetP2()), intorder=intorder)
    basis_p = fem.Basis(mesh, fem.ElementTetP1(), intorder=intorder)
    if getattr(force, "needs_basis", False):
        force = force(basis_u)

    @fem.BilinearForm
    def vector_laplace(u, v, w):
        return ddot(grad(u), grad(v))

    @fem.BilinearForm
    def divergence(u, q, w):
        return div(u) * q

    @fem.LinearForm
    def body_force(v, w):
        return dot(force(w.x), v)

    a = vector_laplace.assemble(basis_u)
    b = divergence.assemble(basis_u, basis_p)
    system = bmat([[a, -b.T], [-b, None]], "csc")
    rhs = np.concatenate([body_force.assemble(basis_u), np.zeros(basis_p.N)])
    fixed = symmetry_dofs(basis_u)
    values = np.zeros(system.shape[0])
    if prescribed is not None:
        values[: basis_u.N] = basis_u.project(prescribed)
    x = fem.solve(*fem.condense(system, rhs, x=values, D=fixed))
    return basis_u, x[: basis_u.N], basis_p, x[basis_u.N :]


def sphere_measures(basis_u, u, radius):
    """(the volume mean of u_z over the sphere, the volume of the sphere the quadrature sees, the
    largest speed at the quadrature points and the centre, u_z at the centre), in the scaled units."""
    field = basis_u.interpolate(u).value  # 3 x nelems x nqp
    x = basis_u.global_coordinates().value
    inside = (x**2).sum(axis=0) < radius**2
    dx = basis_u.dx  # nelems x nqp quadrature weights times |J|
    volume = float((inside * dx).sum())
    mean_uz = float((field[2] * inside * dx).sum()) / volume
    centre = float(velocity_at(basis_u, u, np.zeros((3, 1)))[2][0])
    largest = max(float(np.sqrt((field**2).sum(axis=0)).max()), abs(centre))  # the centre: no quadrature point
    return mean_uz, volume, largest, centre


def velocity_at(basis_u, u, points):
    """(u_x, u_y, u_z) of the eighth's solution at points (3 x n) inside [0, 1/2]^3."""
    out = np.empty((3, points.shape[1]))
    for start in range(0, points.shape[1], 2000):  # in blocks: the element search's memory grows with the points
        block = points[:, start : start + 2000]
        n = block.shape[1]
        values = basis_u.probes(block) @ u
        out[:, start : start + n] = values.reshape(3, n)
    return out[0], out[1], out[2]


def velocity_in_box(basis_u, u, offsets):
    """The velocity at points of the whole cube, given as offsets from its centre (3 x n, units of L),
    by the symmetry: u_x odd in x and z, u_y odd in y and z, u_z even in all three."""
    s = np.sign(offsets)
    s[s == 0] = 1.0
    ux, uy, uz = velocity_at(basis_u, u, np.abs(offsets))
    return np.array([ux * s[0] * s[2], uy * s[1] * s[2], uz])


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m sph.stokes_sphere_reference", description=__doc__.splitlines()[0])
    ap.add_argument("--cells", type=int, default=12, help="cells per side of the eighth (default 12)")
    ap.add_argument("--edge-refine", type=int, default=2, help="further refinements along the sphere (default 2)")
    ap.add_argument("--grading", type=float, default=1.0,
                    help="mesh planes at 0.5 (k / N)^GRADING, fine near the sphere for > 1 (default 1: uniform)")
    ap.add_argument("--length", type=float, default=1.0e-3, help="cube side L, m (default 1e-3)")
    ap.add_argument("--radius", type=float, default=1.5e-4, help="sphere radius R, m (default 1.5e-4)")
    ap.add_argument("--drho", type=float, default=500.0, help="density excess, kg/m^3 (default 500)")
    ap.add_argument("--g", type=float, default=9.81, help="gravity, m/s^2 (default 9.81)")
    ap.add_argument("--viscosity", type=float, default=1.0, help="mu, Pa s (default 1)")
    ap.add_argument("--plain-force", action="store_true",
                    help="do not scale the force to the exact sphere volume (normalised_sphere_force)")
    ap.add_argument("--points", help="an SPH snapshot (.h5) whose fluid particles are the points for --out")
    ap.add_argument("--lattice", type=int, help="instead of --points: the N^3 cell centres of the cube (the t = 0 "
                    "fluid lattice of the scene at N^3)")
    ap.add_argument("--out", help="write the FE velocity at the --points particles (or --lattice) to this .npz")
    args = ap.parse_args(argv)
    if fem is None:
        sys.exit(f"sph.stokes_sphere_reference needs scikit-fem and scipy ({IMPORT_ERROR}); pip install scikit-fem")
    L, radius = args.length, args.radius / args.length
    scale = args.drho * args.g * L**2 / args.viscosity  # m/s per unit of the scaled solution
    per_stokes = L**2 / args.radius**2  # scaled speed -> units of drho g R^2 / mu
    start = time.process_time()
    mesh = eighth_mesh(args.cells, args.edge_refine, radius, args.grading)
    force = sphere_force(radius) if args.plain_force else exact_total_sphere_force(radius)
    basis_u, u, _, _ = solve_taylor_hood(mesh, force)
    mean_uz, volume, largest, centre = sphere_measures(basis_u, u, radius)
    print(f"mesh: {mesh.t.shape[1]} tetrahedra in the eighth ({args.cells}^3 cells x 6, {args.edge_refine} "
          f"refinements along the sphere), {basis_u.N} velocity dofs, {time.process_time() - start:.1f} CPU s")
    print(f"sphere volume seen by the quadrature / exact: {volume / (np.pi / 6.0 * radius**3):.5f}"
          + (" (force not normalised)" if args.plain_force else " (the force scaled by its inverse)"))
    print(f"sphere mean v_z: {mean_uz * scale:.6e} m/s = {mean_uz * per_stokes:.5f} drho g R^2/mu "
          f"({-mean_uz * per_stokes / HADAMARD_RYBCZYNSKI_EQUAL:.4f} of Hadamard-Rybczynski unbounded)")
    print(f"centre v_z:      {centre * scale:.6e} m/s = {centre * per_stokes:.5f} drho g R^2/mu "
          f"({-centre * per_stokes / UNBOUNDED_CENTRE:.4f} of the unbounded 1/3)")
    print(f"largest speed:   {largest * scale:.6e} m/s = {largest * per_stokes:.5f} drho g R^2/mu")
    if args.out:
        if args.lattice:
            c = (np.arange(args.lattice) + 0.5) * L / args.lattice
            pos = np.stack([a.ravel() for a in np.meshgrid(c, c, c, indexing="ij")], axis=1)
            inside = ((pos - 0.5 * L) ** 2).sum(axis=1) <= args.radius**2  # the scene's region (shape circle)
            ids, material = np.full(len(pos), -1), np.where(inside, 1, 0)
        elif args.points:
            from sph.snapshot import read_snapshot

            fluid = read_snapshot(args.points)
            pos, ids, material = fluid.pos, fluid.ids, fluid.material
        else:
            sys.exit("--out needs --points SNAPSHOT.h5 or --lattice N (the points at which to evaluate the field)")
        vel = velocity_in_box(basis_u, u, (pos.T - 0.5 * L) / L) * scale
        np.savez(args.out, x=pos[:, 0], y=pos[:, 1], z=pos[:, 2], u=vel[0], v=vel[1], w=vel[2],
                 ids=ids, material=material, sphere_mean_w=mean_uz * scale, largest_speed=largest * scale)
        print(f"wrote {args.out}: the FE velocity (m/s, mu = {args.viscosity:g} Pa s) at {len(pos)} points")


if __name__ == "__main__":
    main()
