"""sph.stokes_reference: the steady Stokes flow of the sinking-blob set-up by finite elements, an
independent reference for the solver's low-Reynolds-number blob (issue: the Stokes regime).

The set-up (cases/blob_sinking.yaml, docs/scenes.md section 3): a square box of side L with no-slip
walls, one viscosity mu everywhere, and the blob's negative buoyancy as a body force per unit
volume f = (0, -drho g) inside the circle of radius R centred at (cx, cy). Inertia is neglected:

    -mu lap(u) + grad(p) = f,   div(u) = 0 in the box,   u = 0 on its walls.

Scaled by L and by the speed drho g L^2 / mu, this is the same problem for every viscosity, so one
solve gives the flow at t = 0 (and the terminal flow of every run at Re << 1).

Two formulations, solved independently:
- primitive variables with Taylor-Hood elements (P2 velocity, P1 pressure; Taylor & Hood 1973),
  the pressure pinned at one node and then given mean 0;
- the stream function psi (u = (d psi/dy, -d psi/dx)) with Morley's nonconforming plate element
  (Morley 1968): lap^2 psi = curl f / mu weakly, (lap psi, lap phi) = (f, curl phi), psi = d psi/dn = 0
  on the walls (as scikit-fem's example 18 for a creeping flow).
With --blob-viscosity MU_IN (a viscosity contrast, cases/blob_stokes_contrast.yaml) the viscosity is mu
outside the circle and MU_IN inside, and Taylor-Hood solves the stress-divergence form
-div(2 mu(x) D(u)) + grad(p) = f, D(u) = (grad u + grad u^T) / 2, weakly (2 mu D(u), D(v)) - (p, div v)
= (f, v) (for one viscosity the same solution as the Laplacian form); the stream-function check is then
skipped (it assumes one viscosity).
Both on a mesh of the unit square refined uniformly and then again in the cells the circle's edge
crosses (the force jumps there). The tests (python/tests/test_stokes_reference.py) check Taylor-Hood
against a manufactured exact solution (third-order convergence in L2) and the two formulations
against each other on the blob.

usage: python3 -m sph.stokes_reference [--refine N] [--edge-refine K] [--length L] [--radius R]
           [--centre CX CY] [--drho DRHO] [--g G] [--viscosity MU] [--blob-viscosity MU_IN] [--grid N]
           [--out FIELD.npz]
prints the largest speed (m/s and in units of drho g R^2 / mu) of both formulations; --out writes
the Taylor-Hood velocity on an N x N grid of cell centres (x, y, u, v in metres and m/s).
Needs scikit-fem (pip install scikit-fem) and scipy.
"""
import argparse
import sys

import numpy as np

try:
    import skfem as fem
    from skfem.helpers import ddot, div, dd, dot, grad, transpose
    from scipy.sparse import bmat
except ImportError as exc:  # the caller (a test) decides whether that is a skip
    fem = None
    IMPORT_ERROR = exc


def circle_mesh(refine, edge_refine, centre, radius):
    """The unit square refined `refine` times, then `edge_refine` times more in the triangles that
    the circle's edge crosses (some vertex inside, some outside, or the edge passing between)."""
    mesh = fem.MeshTri.init_sqsymmetric().refined(refine)
    for _ in range(edge_refine):
        x, y = mesh.p[0, mesh.t], mesh.p[1, mesh.t]  # 3 x ntri vertex coordinates
        dist = np.hypot(x - centre[0], y - centre[1])
        size = np.max(np.hypot(x - np.roll(x, 1, axis=0), y - np.roll(y, 1, axis=0)), axis=0)
        crossing = (dist.min(axis=0) < radius + size) & (dist.max(axis=0) > radius - size)
        mesh = mesh.refined(np.nonzero(crossing)[0])
    return mesh


def blob_force(centre, radius):
    """f(x) = (0, -1) inside the circle: the buoyancy scaled by drho g."""

    def force(x):
        inside = (x[0] - centre[0]) ** 2 + (x[1] - centre[1]) ** 2 < radius**2
        return np.array([np.zeros_like(x[0]), -inside.astype(float)])

    return force


def solve_taylor_hood(mesh, force, intorder=6, viscosity=None):
    """-lap(u) + grad(p) = force, div u = 0, u = 0 on the boundary (viscosity 1); with `viscosity` (a
    function of x, the viscosity relative to the outer one) -div(2 mu D(u)) + grad(p) = force instead.
    Returns the velocity basis, the velocity coefficients, the pressure basis and the pressure coefficients."""
    basis_u = fem.Basis(mesh, fem.ElementVector(fem.ElementTriP2()), intorder=intorder)
    basis_p = fem.Basis(mesh, fem.ElementTriP1(), intorder=intorder)

    @fem.BilinearForm
    def vector_laplace(u, v, w):
        return ddot(grad(u), grad(v))

    @fem.BilinearForm
    def viscous_stress(u, v, w):
        du, dv = grad(u), grad(v)
        return 2.0 * viscosity(w.x) * ddot(0.5 * (du + transpose(du)), 0.5 * (dv + transpose(dv)))

    @fem.BilinearForm
    def divergence(u, q, w):
        return div(u) * q

    @fem.LinearForm
    def body_force(v, w):
        return dot(force(w.x), v)

    @fem.LinearForm
    def mean(q, w):
        return q

    a = vector_laplace.assemble(basis_u) if viscosity is None else viscous_stress.assemble(basis_u)
    b = divergence.assemble(basis_u, basis_p)
    system = bmat([[a, -b.T], [-b, None]], "csc")
    rhs = np.concatenate([body_force.assemble(basis_u), np.zeros(basis_p.N)])
    # the walls' velocity is 0; the pressure, fixed up to a constant, is pinned at one node (a dense
    # mean-value constraint would fill the sparse factorisation) and then given mean 0
    fixed = np.append(basis_u.get_dofs().all(), basis_u.N)
    x = fem.solve(*fem.condense(system, rhs, D=fixed))
    p = x[basis_u.N :]
    weights = mean.assemble(basis_p)
    p = p - (weights @ p) / weights.sum()
    return basis_u, x[: basis_u.N], basis_p, p


def solve_stream_function(mesh, force, intorder=6):
    """The same flow as lap^2 psi = curl f with Morley elements, psi = d psi/dn = 0 on the boundary.
    Returns the basis and psi's coefficients; the velocity is (d psi/dy, -d psi/dx)."""
    basis = fem.Basis(mesh, fem.ElementTriMorley(), intorder=intorder)

    @fem.BilinearForm
    def biharmonic(psi, phi, w):
        return ddot(dd(psi), dd(phi))

    @fem.LinearForm
    def curl_load(phi, w):
        f = force(w.x)
        dphi = grad(phi)
        return f[0] * dphi[1] - f[1] * dphi[0]  # f . curl(phi), curl(phi) = (d phi/dy, -d phi/dx)

    k = biharmonic.assemble(basis)
    load = curl_load.assemble(basis)
    return basis, fem.solve(*fem.condense(k, load, D=basis.get_dofs().all()))


def blob_viscosity(centre, radius, ratio):
    """mu(x) / mu: `ratio` inside the circle, 1 outside."""

    def viscosity(x):
        inside = (x[0] - centre[0]) ** 2 + (x[1] - centre[1]) ** 2 < radius**2
        return np.where(inside, ratio, 1.0)

    return viscosity


def velocity_at(basis_u, u, points):
    """(u_x, u_y) of the Taylor-Hood solution at points (2 x n)."""
    probe = basis_u.probes(points)  # (2 n) x N: the x components at rows 0..n-1, then y
    values = probe @ u
    n = points.shape[1]
    return values[:n], values[n:]


def largest_speed_taylor_hood(basis_u, u):
    """max |u| over the quadrature points of every element (a dense sample of the P2 field)."""
    field = basis_u.interpolate(u)  # DiscreteField, value shape (2, nelems, nqp)
    return float(np.max(np.hypot(field.value[0], field.value[1])))


def largest_speed_stream_function(basis, psi):
    field = basis.interpolate(psi)
    g = field.grad  # (2, nelems, nqp): (d psi/dx, d psi/dy)
    return float(np.max(np.hypot(g[0], g[1])))


def add_setup_arguments(ap, viscosity=1.0):
    """The set-up's options (mesh, box, blob, density excess, gravity, viscosity), shared with
    sph.blob_track_reference."""
    ap.add_argument("--refine", type=int, default=5, help="uniform refinements of the unit square (default 5)")
    ap.add_argument("--edge-refine", type=int, default=3, help="further refinements along the circle (default 3)")
    ap.add_argument("--length", type=float, default=1.0e-3, help="box side L, m (default 1e-3)")
    ap.add_argument("--radius", type=float, default=1.5e-4, help="blob radius R, m (default 1.5e-4)")
    ap.add_argument("--centre", type=float, nargs=2, default=[5.0e-4, 7.0e-4], help="blob centre, m")
    ap.add_argument("--drho", type=float, default=500.0, help="density excess, kg/m^3 (2D: kg/m^2; default 500)")
    ap.add_argument("--g", type=float, default=9.81, help="gravity, m/s^2 (default 9.81)")
    ap.add_argument("--viscosity", type=float, default=viscosity,
                    help=f"mu, Pa s (default {viscosity:g}; outside the blob)")


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m sph.stokes_reference", description=__doc__.splitlines()[0])
    add_setup_arguments(ap)
    ap.add_argument("--blob-viscosity", type=float, help="mu inside the blob, Pa s (default: --viscosity)")
    ap.add_argument("--grid", type=int, default=40, help="grid of cell centres for --out (default 40)")
    ap.add_argument("--out", help="write the Taylor-Hood velocity on the grid to this .npz")
    args = ap.parse_args(argv)
    if fem is None:
        sys.exit(f"sph.stokes_reference needs scikit-fem and scipy ({IMPORT_ERROR}); pip install scikit-fem")
    L = args.length
    centre = (args.centre[0] / L, args.centre[1] / L)
    radius = args.radius / L
    scale = args.drho * args.g * L**2 / args.viscosity  # m/s per unit of the scaled solution
    per_stokes = L**2 / args.radius**2  # the scaled speed in units of drho g R^2 / mu
    mesh = circle_mesh(args.refine, args.edge_refine, centre, radius)
    force = blob_force(centre, radius)
    contrast = args.blob_viscosity is not None and args.blob_viscosity != args.viscosity
    ratio = args.blob_viscosity / args.viscosity if contrast else 1.0
    viscosity = blob_viscosity(centre, radius, ratio) if contrast else None
    basis_u, u, _, _ = solve_taylor_hood(mesh, force, viscosity=viscosity)
    th = largest_speed_taylor_hood(basis_u, u)
    print(f"mesh: {mesh.t.shape[1]} triangles ({args.refine} uniform + {args.edge_refine} edge refinements)"
          + (f"; blob viscosity {ratio:g} x the outer {args.viscosity:g} Pa s" if contrast else ""))
    print(f"largest speed, Taylor-Hood P2/P1:       {th * scale:.6e} m/s = {th * per_stokes:.5f} drho g R^2/mu")
    if not contrast:
        basis_s, psi = solve_stream_function(mesh, force)
        sf = largest_speed_stream_function(basis_s, psi)
        print(f"largest speed, stream function Morley:  {sf * scale:.6e} m/s = {sf * per_stokes:.5f} drho g R^2/mu")
    if args.out:
        centres = (np.arange(args.grid) + 0.5) / args.grid
        gx, gy = np.meshgrid(centres, centres, indexing="ij")
        ux, uy = velocity_at(basis_u, u, np.vstack([gx.ravel(), gy.ravel()]))
        np.savez(args.out, x=gx.ravel() * L, y=gy.ravel() * L, u=ux * scale, v=uy * scale, blob_viscosity_ratio=ratio)
        print(f"wrote {args.out}: the velocity (m/s) at {args.grid} x {args.grid} cell centres")


if __name__ == "__main__":
    main()
