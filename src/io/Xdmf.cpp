// Xdmf: writes the XDMF 2 description (Polyvertex grids over HDF5 datasets) of a particle snapshot.
#include "sph/io/Xdmf.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

namespace sph {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

void dataItem(std::ostream& os, const std::string& indent, const std::string& h5File, const XdmfGrid& grid,
              const XdmfField& f) {
  os << indent << "<DataItem Dimensions=\"" << grid.count;
  if (f.components > 1) os << ' ' << f.components;
  os << "\" NumberType=\"" << f.numberType << "\" Precision=\"" << f.precision << "\" Format=\"HDF\">"
     << xmlEscape(h5File) << ':' << xmlEscape(grid.h5Group) << '/' << xmlEscape(f.name) << "</DataItem>\n";
}

/// Writes `text` to `path` via `path`.tmp renamed into place; on any failure the temporary file is
/// removed and the error names it with the C library's reason (a full disk: "No space left on device").
void writeAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::out | std::ios::trunc);
    if (!out) throw std::runtime_error("writeXdmf: cannot create '" + tmp + "': " + std::strerror(errno));
    out << text;
    if (out) out.flush();
    if (out) out.close();  // the last buffered bytes and the close itself can fail too
    if (!out) {
      const std::string why = errno ? std::strerror(errno) : "I/O error";
      out.close();
      std::remove(tmp.c_str());
      throw std::runtime_error("writeXdmf: cannot write '" + tmp + "': " + why);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("writeXdmf: cannot rename '" + tmp + "' to '" + path + "': " + why);
  }
}

/// The index NNNN of a file name "snapshot_NNNN<suffix>", or -1.
int indexOfName(const std::string& name, const std::string& suffix) {
  const std::string prefix = "snapshot_";
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      !endsWith(name, suffix))
    return -1;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.empty() || digits.size() > 9) return -1;
  for (char c : digits)
    if (c < '0' || c > '9') return -1;
  return std::stoi(digits);
}

}  // namespace

std::string xdmfPathFor(const std::string& h5Path) {
  if (endsWith(h5Path, ".h5")) return h5Path.substr(0, h5Path.size() - 3) + ".xmf";
  if (endsWith(h5Path, ".hdf5")) return h5Path.substr(0, h5Path.size() - 5) + ".xmf";
  return h5Path + ".xmf";
}

void writeXdmf(const std::string& xmfPath, const std::string& h5FileName, double time,
               const std::vector<XdmfGrid>& grids) {
  std::ostringstream os;
  os << std::setprecision(17);
  os << "<?xml version=\"1.0\" ?>\n"
     << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
     << "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"2.0\">\n"
     << "  <Domain>\n"
     << "    <Grid Name=\"Particles\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
     << "      <Time Value=\"" << time << "\"/>\n";
  for (const XdmfGrid& grid : grids) {
    if (grid.count == 0) continue;
    os << "      <Grid Name=\"" << xmlEscape(grid.name) << "\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << time << "\"/>\n"
       << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << grid.count
       << "\" NodesPerElement=\"1\"/>\n";
    os << "        <Information Name=\"CoordinateOffset\" Value=\"" << grid.coordinateOffset[0] << ' '
       << grid.coordinateOffset[1] << ' ' << grid.coordinateOffset[2] << "\"/>\n";
    for (const XdmfField& f : grid.fields) {
      if (f.name != "Coordinates") continue;
      os << "        <Geometry GeometryType=\"XYZ\">\n";
      dataItem(os, "          ", h5FileName, grid, f);
      os << "        </Geometry>\n";
    }
    for (const XdmfField& f : grid.fields) {
      if (f.name == "Coordinates") continue;
      os << "        <Attribute Name=\"" << xmlEscape(f.name) << "\" AttributeType=\""
         << (f.components == 3 ? "Vector" : "Scalar") << "\" Center=\"Node\">\n";
      if (!f.units.empty()) os << "          <Information Name=\"Units\" Value=\"" << xmlEscape(f.units) << "\"/>\n";
      dataItem(os, "          ", h5FileName, grid, f);
      os << "        </Attribute>\n";
    }
    os << "      </Grid>\n";
  }
  os << "    </Grid>\n  </Domain>\n</Xdmf>\n";

  writeAtomically(xmfPath, os.str());
}

int snapshotIndexOf(const std::string& h5Path) {
  const std::size_t slash = h5Path.find_last_of('/');
  return indexOfName(slash == std::string::npos ? h5Path : h5Path.substr(slash + 1), ".h5");
}

int writeRunXdmf(const std::string& directory, int lastIndex) {
  namespace fs = std::filesystem;
  const fs::path dir = directory.empty() ? fs::path(".") : fs::path(directory);
  std::map<int, fs::path> members;  // index order
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const int index = indexOfName(it->path().filename().string(), ".xmf");
    if (index >= 0 && index <= lastIndex) members[index] = it->path();
  }
  if (ec) throw std::runtime_error("writeXdmf: cannot list '" + dir.string() + "': " + ec.message());
  std::ostringstream os;
  os << "<?xml version=\"1.0\" ?>\n"
     << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
     << "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"2.0\">\n"
     << "  <Domain>\n"
     << "    <Grid Name=\"Run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  int listed = 0;
  for (const auto& [index, path] : members) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string xml = text.str();
    // The snapshot's spatial collection: from its first <Grid to the </Grid> before </Domain>.
    const std::size_t first = xml.find("<Grid"), domainEnd = xml.rfind("</Domain>");
    const std::size_t last = domainEnd == std::string::npos ? std::string::npos : xml.rfind("</Grid>", domainEnd);
    if (!in.good() && !in.eof()) throw std::runtime_error("writeXdmf: cannot read '" + path.string() + "'");
    if (first == std::string::npos || last == std::string::npos || last < first) continue;  // not ours: skipped
    std::istringstream lines(xml.substr(first, last + 7 - first));
    os << "      <!-- " << path.filename().string() << " -->\n";
    bool firstLine = true;
    for (std::string line; std::getline(lines, line); firstLine = false)
      os << (firstLine ? "      " : "  ") << line << '\n';
    ++listed;
  }
  os << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  writeAtomically((dir / kRunXdmfName).string(), os.str());
  return listed;
}

}  // namespace sph
