#include "cfd/mesh/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <iomanip>
#include <sstream>

#include "cfd/mesh/mesh_builder.hpp"
#include "freerun/json_input.hpp"

namespace freerun::cfd {

namespace fs = std::filesystem;

namespace {

void foam_header(std::ostream& o, const std::string& cls, const std::string& object) {
  o << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       " << cls
    << ";\n    location    \"constant/polyMesh\";\n    object      " << object << ";\n}\n\n";
}

/// Tokenizer for OpenFOAM dictionaries/lists: strips comments, splits (){};
class FoamTokens {
 public:
  FoamTokens(const std::string& file) : file_(file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file, "", "a readable polyMesh file", "no such file");
    std::stringstream ss;
    ss << in.rdbuf();
    text_ = ss.str();
  }
  bool next(std::string& tok) {
    skip();
    if (pos_ >= text_.size()) return false;
    const char c = text_[pos_];
    if (c == '(' || c == ')' || c == '{' || c == '}' || c == ';') {
      tok.assign(1, c);
      ++pos_;
      return true;
    }
    if (c == '"') {
      const std::size_t e = text_.find('"', pos_ + 1);
      if (e == std::string::npos) fail("a closing quote", "end of file");  // (pos_ = npos + 1 was 0: a loop)
      tok = text_.substr(pos_ + 1, e - pos_ - 1);
      pos_ = e + 1;
      return true;
    }
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
           std::string("(){};").find(text_[pos_]) == std::string::npos)
      ++pos_;
    tok = text_.substr(b, pos_ - b);
    return true;
  }
  std::string expect_any(const char* what) {
    std::string t;
    if (!next(t)) fail(what, "end of file");
    return t;
  }
  void expect(const std::string& t) {
    const std::string got = expect_any(("'" + t + "'").c_str());
    if (got != t) fail(("'" + t + "'").c_str(), "'" + got + "'");
  }
  long integer(const char* what) {
    const std::string t = expect_any(what);
    char* end = nullptr;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (end == t.c_str() || *end) fail(what, "'" + t + "'");
    return v;
  }
  double real(const char* what) {
    const std::string t = expect_any(what);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end) fail(what, "'" + t + "'");
    return v;
  }
  /// Skip the FoamFile header dictionary if present.
  void skip_header() {
    const std::size_t save = pos_;
    std::string t;
    if (next(t) && t == "FoamFile") {
      int depth = 0;
      while (next(t)) {
        if (t == "{") ++depth;
        if (t == "}" && --depth == 0) return;
      }
    }
    pos_ = save;
  }
  /// Read an integer count that may be preceded by nothing else; handles "N(" compact.
  [[noreturn]] void fail(const char* expected, const std::string& found) const {
    int line = 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + std::min(pos_, text_.size()), '\n'));
    throw InputError(file_, "line " + std::to_string(line), expected, found);
  }
  const std::string& file() const { return file_; }

 private:
  void skip() {
    while (pos_ < text_.size()) {
      if (std::isspace(static_cast<unsigned char>(text_[pos_]))) {
        ++pos_;
      } else if (text_.compare(pos_, 2, "//") == 0) {
        pos_ = text_.find('\n', pos_);
        if (pos_ == std::string::npos) pos_ = text_.size();
      } else if (text_.compare(pos_, 2, "/*") == 0) {
        pos_ = text_.find("*/", pos_);
        pos_ = pos_ == std::string::npos ? text_.size() : pos_ + 2;
      } else {
        break;
      }
    }
  }
  std::string file_, text_;
  std::size_t pos_ = 0;
};

template <class F>
void read_list(FoamTokens& t, const char* what, F&& element) {
  t.skip_header();
  const long n = t.integer(what);
  t.expect("(");
  for (long i = 0; i < n; ++i) element(i);
  t.expect(")");
}

std::vector<int> read_label_list(const std::string& file) {
  FoamTokens t(file);
  std::vector<int> out;
  read_list(t, "a list size", [&](long) {
    const long label = t.integer("a cell label");
    if (label < 0 || label > std::numeric_limits<int>::max())
      throw InputError(file, "entry " + std::to_string(out.size()),
                       "a cell label in [0, " + std::to_string(std::numeric_limits<int>::max()) + "]",
                       std::to_string(label));
    out.push_back(static_cast<int>(label));
  });
  return out;
}

}  // namespace

void write_polymesh(const Mesh& m, const std::string& dir) {
  fs::create_directories(dir);
  {
    std::ofstream o(dir + "/points");
    foam_header(o, "vectorField", "points");
    o << m.points.size() << "\n(\n" << std::setprecision(17);
    for (const auto& p : m.points) o << '(' << p.x() << ' ' << p.y() << ' ' << p.z() << ")\n";
    o << ")\n";
  }
  {
    std::ofstream o(dir + "/faces");
    foam_header(o, "faceList", "faces");
    o << m.n_faces() << "\n(\n";
    for (int f = 0; f < m.n_faces(); ++f) {
      o << m.face_size(f) << '(';
      for (int k = 0; k < m.face_size(f); ++k) o << (k ? " " : "") << m.face_begin(f)[k];
      o << ")\n";
    }
    o << ")\n";
  }
  auto write_labels = [&](const std::string& name, const std::vector<int>& v) {
    std::ofstream o(dir + "/" + name);
    std::ostringstream note;
    o << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       labelList;\n"
      << "    note        \"nPoints:" << m.points.size() << " nCells:" << m.n_cells << " nFaces:" << m.n_faces()
      << " nInternalFaces:" << m.n_internal_faces() << "\";\n    location    \"constant/polyMesh\";\n    object      "
      << name << ";\n}\n\n";
    o << v.size() << "\n(\n";
    for (int x : v) o << x << '\n';
    o << ")\n";
  };
  write_labels("owner", m.owner);
  write_labels("neighbour", m.neighbour);
  {
    std::ofstream o(dir + "/boundary");
    foam_header(o, "polyBoundaryMesh", "boundary");
    o << m.patches.size() << "\n(\n";
    for (const auto& p : m.patches) {
      o << "    " << p.name << "\n    {\n        type            " << to_string(p.kind) << ";\n";
      if (p.kind != PatchKind::patch) o << "        inGroups        1(" << to_string(p.kind) << ");\n";
      o << "        nFaces          " << p.size << ";\n        startFace       " << p.start << ";\n    }\n";
    }
    o << ")\n";
  }
}

Mesh read_polymesh(const std::string& dir) {
  Mesh m;
  {
    FoamTokens t(dir + "/points");
    read_list(t, "a point count", [&](long) {
      t.expect("(");
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = t.real("a coordinate");
      t.expect(")");
      m.points.push_back(p);
    });
  }
  {
    FoamTokens t(dir + "/faces");
    std::vector<int> pts;
    read_list(t, "a face count", [&](long) {
      const long n = t.integer("a face size");
      // a face of a polyhedral mesh has a few to a few hundred points
      if (n < 0 || n > 100000)
        throw InputError(dir + "/faces", "face " + std::to_string(m.n_faces()), "a face size in [0, 100000]",
                         std::to_string(n));
      t.expect("(");
      pts.resize(n);
      for (long k = 0; k < n; ++k) {
        const long label = t.integer("a point label");
        if (label < 0 || label > std::numeric_limits<int>::max())
          throw InputError(dir + "/faces", "face " + std::to_string(m.n_faces()),
                           "point labels in [0, " + std::to_string(std::numeric_limits<int>::max()) + "]",
                           std::to_string(label));
        pts[k] = static_cast<int>(label);
      }
      t.expect(")");
      m.add_face(pts);
    });
  }
  m.owner = read_label_list(dir + "/owner");
  m.neighbour = read_label_list(dir + "/neighbour");
  if (static_cast<int>(m.owner.size()) != m.n_faces())
    throw InputError(dir + "/owner", "", std::to_string(m.n_faces()) + " entries (one per face)",
                     std::to_string(m.owner.size()));
  int max_cell = -1;
  for (int c : m.owner) max_cell = std::max(max_cell, c);
  for (int c : m.neighbour) max_cell = std::max(max_cell, c);
  m.n_cells = max_cell + 1;
  {
    FoamTokens t(dir + "/boundary");
    t.skip_header();
    const long n = t.integer("a patch count");
    t.expect("(");
    for (long i = 0; i < n; ++i) {
      Patch p;
      p.name = t.expect_any("a patch name");
      t.expect("{");
      bool have_start = false, have_size = false;
      std::string key;
      while ((key = t.expect_any("a keyword or '}'")) != "}") {
        if (key == "type") {
          bool ok = true;
          const std::string ty = t.expect_any("a patch type");
          p.kind = patch_kind_from_string(ty, &ok);
          t.expect(";");
        } else if (key == "nFaces") {
          p.size = static_cast<int>(t.integer("nFaces"));
          have_size = true;
          t.expect(";");
        } else if (key == "startFace") {
          p.start = static_cast<int>(t.integer("startFace"));
          have_start = true;
          t.expect(";");
        } else {  // inGroups, physicalType, ...: skip to ';'
          int depth = 0;
          std::string s;
          while ((s = t.expect_any("';'")) != ";" || depth > 0) {
            if (s == "(") ++depth;
            if (s == ")") --depth;
          }
        }
      }
      if (!have_start || !have_size)
        throw InputError(dir + "/boundary", "patch " + p.name, "nFaces and startFace", "one missing");
      m.patches.push_back(p);
    }
  }
  check_mesh_topology(m, dir).throw_if_any();  // labels first: geometry indexes by them
  m.update_geometry();
  validate_mesh(m, dir);
  return m;
}

// ---- gmsh --------------------------------------------------------------------------------

Mesh read_gmsh(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "", "a readable gmsh file", "no such file");
  std::string line;
  std::map<int, std::string> phys_names;       // (dim 2) tag -> name
  std::map<int, int> surface_entity_phys;      // entity tag -> physical tag
  std::map<long, int> node_index;
  MeshBuilder b;
  struct Elem {
    int type;
    int entity;
    std::vector<long> nodes;
  };
  std::vector<Elem> surf, vol;
  auto fail = [&](const std::string& exp, const std::string& found) { throw InputError(file, "", exp, found); };
  // counts of a section header: read, not negative, and no more entries than the file has
  // bytes (a damaged count otherwise loops or allocates without end)
  const long bytes = static_cast<long>(std::filesystem::file_size(file));
  auto counts = [&](const char* section, std::initializer_list<long> ns) {
    if (!in) fail(std::string("the numbers of the ") + section + " section", "text that is not a count, or the end of the file");
    for (long n : ns)
      if (n < 0 || n > bytes) fail(std::string("counts of the ") + section + " section from 0 to the file's size", std::to_string(n));
  };
  while (std::getline(in, line)) {
    if (line.rfind("$MeshFormat", 0) == 0) {
      double ver = 0;
      int ft = 0, ds = 0;
      in >> ver >> ft >> ds;
      counts("$MeshFormat", {});
      if (ver < 4.0 || ver >= 5.0) fail("gmsh format version 4", std::to_string(ver));
      if (ft != 0) fail("an ASCII gmsh file", "binary");
    } else if (line.rfind("$PhysicalNames", 0) == 0) {
      long n = 0;
      in >> n;
      counts("$PhysicalNames", {n});
      for (long i = 0; i < n; ++i) {
        int dim = 0, tag = 0;
        std::string name;
        in >> dim >> tag;
        counts("$PhysicalNames", {});
        std::getline(in, name);
        const auto a = name.find('"'), e = name.rfind('"');
        name = a == std::string::npos ? name : name.substr(a + 1, e - a - 1);
        if (dim == 2) phys_names[tag] = name;
      }
    } else if (line.rfind("$Entities", 0) == 0) {
      long np = 0, nc = 0, ns = 0, nv = 0;
      in >> np >> nc >> ns >> nv;
      counts("$Entities", {np, nc, ns, nv});
      std::string rest;
      std::getline(in, rest);
      for (long i = 0; i < np + nc; ++i) std::getline(in, rest);
      for (long i = 0; i < ns; ++i) {
        std::getline(in, rest);
        std::istringstream s(rest);
        int tag;
        double bb[6];
        long nphys;
        s >> tag;
        for (double& x : bb) s >> x;
        s >> nphys;
        if (nphys > 0) {
          int pt;
          s >> pt;
          surface_entity_phys[tag] = std::abs(pt);
        }
      }
      for (long i = 0; i < nv; ++i) std::getline(in, rest);
    } else if (line.rfind("$Nodes", 0) == 0) {
      long nblocks = 0, nnodes = 0, mn = 0, mx = 0;
      in >> nblocks >> nnodes >> mn >> mx;
      counts("$Nodes", {nblocks, nnodes});
      for (long bI = 0; bI < nblocks; ++bI) {
        int edim = 0, etag = 0, param = 0;
        long n = 0;
        in >> edim >> etag >> param >> n;
        counts("$Nodes", {n});
        std::vector<long> tags(n);
        for (auto& t : tags) in >> t;
        for (long i = 0; i < n; ++i) {
          Vec3 p;
          in >> p.x() >> p.y() >> p.z();
          counts("$Nodes", {});
          if (param) fail("nodes without parametric coordinates", "parametric nodes");
          node_index[tags[i]] = b.add_point(p);
        }
      }
    } else if (line.rfind("$Elements", 0) == 0) {
      long nblocks = 0, nel = 0, mn = 0, mx = 0;
      in >> nblocks >> nel >> mn >> mx;
      counts("$Elements", {nblocks, nel});
      for (long bI = 0; bI < nblocks; ++bI) {
        int edim = 0, etag = 0, etype = 0;
        long n = 0;
        in >> edim >> etag >> etype >> n;
        counts("$Elements", {n});
        const int nn = etype == 2 ? 3 : etype == 3 ? 4 : etype == 4 ? 4 : etype == 5 ? 8 : etype == 6 ? 6 : etype == 7 ? 5 : etype == 15 ? 1 : etype == 1 ? 2 : -1;
        if (nn < 0) fail("linear elements (types 1-7, 15)", "element type " + std::to_string(etype));
        for (long i = 0; i < n; ++i) {
          long tag;
          in >> tag;
          Elem e{etype, etag, std::vector<long>(nn)};
          for (auto& x : e.nodes) in >> x;
          counts("$Elements", {});
          if (edim == 2) surf.push_back(std::move(e));
          if (edim == 3) vol.push_back(std::move(e));
        }
      }
    }
  }
  if (vol.empty()) fail("3-D elements", "none");
  auto nid = [&](long t) {
    auto it = node_index.find(t);
    if (it == node_index.end()) fail("element nodes listed in $Nodes", "node " + std::to_string(t));
    return it->second;
  };
  // boundary faces: map sorted node set -> patch
  std::map<std::vector<int>, int> face_patch;
  for (const auto& e : surf) {
    auto pit = surface_entity_phys.find(e.entity);
    std::string name = pit != surface_entity_phys.end() && phys_names.count(pit->second)
                           ? phys_names[pit->second]
                           : "surface_" + std::to_string(e.entity);
    const int patch = b.add_patch(name, PatchKind::patch);
    std::vector<int> key;
    for (long t : e.nodes) key.push_back(nid(t));
    std::sort(key.begin(), key.end());
    face_patch[key] = patch;
  }
  const int default_patch = -1;
  auto tag_of = [&](const std::vector<int>& f) {
    std::vector<int> key = f;
    std::sort(key.begin(), key.end());
    auto it = face_patch.find(key);
    return it == face_patch.end() ? default_patch : it->second;
  };
  for (const auto& e : vol) {
    std::vector<int> v;
    for (long t : e.nodes) v.push_back(nid(t));
    b.begin_cell();
    auto face = [&](std::initializer_list<int> idx) {
      std::vector<int> f;
      for (int i : idx) f.push_back(v[i]);
      b.add_cell_face(f, tag_of(f));
    };
    // gmsh node orders (outward faces)
    switch (e.type) {
      case 4:  // tet 0123
        face({0, 2, 1}); face({0, 1, 3}); face({0, 3, 2}); face({1, 2, 3});
        break;
      case 5:  // hex, same ordering as VTK
        face({0, 4, 7, 3}); face({1, 2, 6, 5}); face({0, 1, 5, 4});
        face({3, 7, 6, 2}); face({0, 3, 2, 1}); face({4, 5, 6, 7});
        break;
      case 6:  // prism 012 bottom, 345 top
        face({0, 2, 1}); face({3, 4, 5}); face({0, 1, 4, 3}); face({1, 2, 5, 4}); face({0, 3, 5, 2});
        break;
      case 7:  // pyramid 0123 base, 4 apex
        face({0, 3, 2, 1}); face({0, 1, 4}); face({1, 2, 4}); face({2, 3, 4}); face({3, 0, 4});
        break;
    }
  }
  Mesh m = b.build(file);
  // orientation fix for elements given with inverted node order: flip negative cells is
  // not attempted; check_mesh reports them.
  validate_mesh(m, file);
  return m;
}

// ---- VTK ---------------------------------------------------------------------------------

namespace {
bool hex_vertices(const Mesh& m, int c, int v[8]) {
  const int b = m.cell_face_offsets[c], e = m.cell_face_offsets[c + 1];
  if (e - b != 6) return false;
  for (int k = b; k < e; ++k)
    if (m.face_size(m.cell_faces[k]) != 4) return false;
  // bottom face = first face, oriented inward (so that it is counter-clockwise seen from inside)
  const int f0 = m.cell_faces[b];
  int bot[4];
  for (int i = 0; i < 4; ++i) bot[i] = m.face_begin(f0)[i];
  if (m.owner[f0] == c) std::reverse(bot, bot + 4);  // owner's face points outward
  // for each bottom vertex, find the top vertex joined by an edge not in the bottom face
  for (int i = 0; i < 4; ++i) {
    v[i] = bot[i];
    v[i + 4] = -1;
  }
  for (int k = b + 1; k < e; ++k) {
    const int f = m.cell_faces[k];
    const int* p = m.face_begin(f);
    for (int i = 0; i < 4; ++i) {
      for (int bi = 0; bi < 4; ++bi) {
        if (p[i] != bot[bi]) continue;
        for (int nb : {p[(i + 1) % 4], p[(i + 3) % 4]}) {
          if (std::find(bot, bot + 4, nb) == bot + 4) v[bi + 4] = nb;
        }
      }
    }
  }
  for (int i = 4; i < 8; ++i)
    if (v[i] < 0) return false;
  return true;
}
}  // namespace

void write_vtk(const Mesh& m, const std::string& file, const std::vector<VtkCellField>& fields) {
  std::ofstream o(file);
  o << "# vtk DataFile Version 3.0\nfreerun mesh\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " << m.points.size()
    << " double\n" << std::setprecision(9);
  for (const auto& p : m.points) o << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  std::vector<std::vector<int>> conn(m.n_cells);
  std::vector<int> types(m.n_cells);
  std::size_t total = 0;
  for (int c = 0; c < m.n_cells; ++c) {
    int v[8];
    if (hex_vertices(m, c, v)) {
      conn[c].assign(v, v + 8);
      types[c] = 12;
    } else {
      const int b = m.cell_face_offsets[c], e = m.cell_face_offsets[c + 1];
      conn[c].push_back(e - b);
      for (int k = b; k < e; ++k) {
        const int f = m.cell_faces[k];
        std::vector<int> pts(m.face_begin(f), m.face_begin(f) + m.face_size(f));
        if (m.owner[f] != c) std::reverse(pts.begin(), pts.end());
        conn[c].push_back(static_cast<int>(pts.size()));
        conn[c].insert(conn[c].end(), pts.begin(), pts.end());
      }
      types[c] = 42;
    }
    total += conn[c].size() + 1;
  }
  o << "CELLS " << m.n_cells << ' ' << total << '\n';
  for (const auto& c : conn) {
    o << c.size();
    for (int x : c) o << ' ' << x;
    o << '\n';
  }
  o << "CELL_TYPES " << m.n_cells << '\n';
  for (int t : types) o << t << '\n';
  if (!fields.empty()) o << "CELL_DATA " << m.n_cells << '\n';
  for (const auto& f : fields) {
    if (f.components == 3) {
      o << "VECTORS " << f.name << " double\n";
    } else {
      o << "SCALARS " << f.name << " double 1\nLOOKUP_TABLE default\n";
    }
    for (int c = 0; c < m.n_cells; ++c) {
      for (int k = 0; k < f.components; ++k) o << (k ? " " : "") << f.values[c * f.components + k];
      o << '\n';
    }
  }
}

void write_vtk_patches(const Mesh& m, const std::string& file, const std::vector<int>& patches,
                       const std::vector<VtkCellField>& face_fields) {
  std::ofstream o(file);
  o << "# vtk DataFile Version 3.0\nfreerun patches\nASCII\nDATASET POLYDATA\nPOINTS " << m.points.size()
    << " double\n" << std::setprecision(9);
  for (const auto& p : m.points) o << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  std::size_t n = 0, total = 0;
  for (int pi : patches) {
    const Patch& p = m.patches[pi];
    for (int f = p.start; f < p.start + p.size; ++f) {
      ++n;
      total += m.face_size(f) + 1;
    }
  }
  o << "POLYGONS " << n << ' ' << total << '\n';
  for (int pi : patches) {
    const Patch& p = m.patches[pi];
    for (int f = p.start; f < p.start + p.size; ++f) {
      o << m.face_size(f);
      for (int k = 0; k < m.face_size(f); ++k) o << ' ' << m.face_begin(f)[k];
      o << '\n';
    }
  }
  if (!face_fields.empty()) o << "CELL_DATA " << n << '\n';
  for (const auto& f : face_fields) {
    if (f.components == 3) {
      o << "VECTORS " << f.name << " double\n";
    } else {
      o << "SCALARS " << f.name << " double 1\nLOOKUP_TABLE default\n";
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < f.components; ++k) o << (k ? " " : "") << f.values[i * f.components + k];
      o << '\n';
    }
  }
}

}  // namespace freerun::cfd
