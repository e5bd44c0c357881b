// Painted solution: area selection, nodal values and the VTK time-series writer (painting.hpp).
#include "solver/body/painting.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "common/error.hpp"
#include "solver/body/variables.hpp"

namespace flexrail::body {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kDeg = std::numbers::pi / 180;

struct ComponentName {
  PaintComponent component;
  const char* name;
};
constexpr ComponentName kComponents[] = {
    {PaintComponent::UX, "UX"},     {PaintComponent::UY, "UY"},    {PaintComponent::UZ, "UZ"},
    {PaintComponent::USUM, "USUM"}, {PaintComponent::SX, "SX"},    {PaintComponent::SY, "SY"},
    {PaintComponent::SZ, "SZ"},     {PaintComponent::TXY, "TXY"},  {PaintComponent::TYZ, "TYZ"},
    {PaintComponent::TXZ, "TXZ"},   {PaintComponent::P1, "P1"},    {PaintComponent::P2, "P2"},
    {PaintComponent::P3, "P3"},     {PaintComponent::PEQV, "PEQV"}};

bool is_displacement(PaintComponent c) {
  return c == PaintComponent::UX || c == PaintComponent::UY || c == PaintComponent::UZ ||
         c == PaintComponent::USUM;
}

// α in [0, 2π) of a point off the axis: x = −ρ sin α, z = −ρ cos α (revolved_layout.hpp).
double mesh_angle(double x, double z) {
  double a = std::atan2(-x, -z);
  return a < 0 ? a + kTwoPi : a;
}

// Sector start and width in rad; φ_min > φ_max wraps through 0.
double sector_width(const PaintSpec& spec) {
  double w = (spec.angle_max - spec.angle_min) * kDeg;
  return w > 0 ? w : w + kTwoPi;
}

// Faces of the C3D8 / C3D6 node order (mesh.hpp), 0-based; -1 pads a triangle. Orientation is
// fixed afterwards from the element centroid, so only the cyclic order matters here.
constexpr std::array<std::array<int, 4>, 6> kHexFaces{
    {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
constexpr std::array<std::array<int, 4>, 5> kWedgeFaces{
    {{0, 1, 2, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}};

struct FaceRef {
  std::array<std::int32_t, 4> key;  // sorted node ids (-1 first for a triangle)
  std::int32_t element;
  std::int8_t face;
};

double mesh_size(const fem::Mesh& mesh) {
  if (mesh.node_count() == 0) return 0;
  return (mesh.nodes.colwise().maxCoeff() - mesh.nodes.colwise().minCoeff()).maxCoeff();
}

[[noreturn]] void fail_outside(const fem::Mesh& mesh, const PaintSpec& spec, double tol) {
  double a_lo = 360, a_hi = 0;
  for (std::int64_t i = 0; i < mesh.node_count(); ++i) {
    if (std::hypot(mesh.nodes(i, 0), mesh.nodes(i, 2)) <= tol) continue;
    double a = mesh_angle(mesh.nodes(i, 0), mesh.nodes(i, 2)) / kDeg;
    a_lo = std::min(a_lo, a);
    a_hi = std::max(a_hi, a);
  }
  fail(
      "painted area y {} .. {} m, angle {} .. {} deg: no surface face of the wheelset lies "
      "inside it (the mesh spans y {} .. {} m and angles {} .. {} deg from the lower vertical "
      "radius)",
      spec.y_min, spec.y_max, spec.angle_min, spec.angle_max, mesh.nodes.col(1).minCoeff(),
      mesh.nodes.col(1).maxCoeff(), a_lo, a_hi);
}

void write_vtu(const std::string& path, const fem::Mesh& mesh, const PaintSurface& surface,
               const PaintSpec& spec, const PaintFrameValues& v) {
  std::ofstream out(path);
  if (!out) fail("{}: cannot open for writing", path);
  const int np = surface.point_count(), nf = surface.face_count();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
         "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n";
  out << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", np, nf);
  const char* comp = paint_component_name(spec.component);
  out << fmt::format("<PointData Scalars=\"{}\" Vectors=\"displacement\">\n", comp);
  out << fmt::format("<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n", comp);
  for (int p = 0; p < np; ++p) out << fmt::format("{}\n", v.value(p));
  out << "</DataArray>\n<DataArray type=\"Float64\" Name=\"displacement\" "
         "NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (int p = 0; p < np; ++p)
    out << fmt::format("{} {} {}\n", v.displacement(0, p), v.displacement(1, p),
                       v.displacement(2, p));
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"node_label\" format=\"ascii\">\n";
  for (int p = 0; p < np; ++p)
    out << mesh.node_label(surface.nodes[static_cast<std::size_t>(p)]) << '\n';
  out << "</DataArray>\n</PointData>\n<Points>\n"
         "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (int p = 0; p < np; ++p) {
    Eigen::Vector3d x = mesh.nodes.row(surface.nodes[static_cast<std::size_t>(p)]).transpose() +
                        spec.displacement_scale * v.displacement.col(p);
    out << fmt::format("{} {} {}\n", x(0), x(1), x(2));
  }
  out << "</DataArray>\n</Points>\n<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (int f = 0; f < nf; ++f) {
    for (auto k = surface.face_offsets[static_cast<std::size_t>(f)];
         k < surface.face_offsets[static_cast<std::size_t>(f) + 1]; ++k)
      out << surface.face_points[static_cast<std::size_t>(k)] << ' ';
    out << '\n';
  }
  out << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (int f = 0; f < nf; ++f) out << surface.face_offsets[static_cast<std::size_t>(f) + 1] << '\n';
  // VTK_TRIANGLE = 5, VTK_QUAD = 9 (VTK file-format manual, cell types).
  out << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int f = 0; f < nf; ++f)
    out << (surface.face_offsets[static_cast<std::size_t>(f) + 1] -
                        surface.face_offsets[static_cast<std::size_t>(f)] ==
                    3
                ? 5
                : 9)
        << '\n';
  out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  out.close();
  if (!out) fail("{}: write error", path);
}

}  // namespace

PaintComponent parse_paint_component(const std::string& name) {
  std::string upper = name;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  for (const auto& c : kComponents)
    if (upper == c.name) return c.component;
  fail(
      "painted solution: unknown component '{}'; expected one of UX UY UZ USUM SX SY SZ TXY TYZ "
      "TXZ P1 P2 P3 PEQV",
      name);
}

const char* paint_component_name(PaintComponent c) {
  for (const auto& k : kComponents)
    if (k.component == c) return k.name;
  return "?";
}

void validate_paint_spec(const PaintSpec& s) {
  if (!std::isfinite(s.y_min) || !std::isfinite(s.y_max) || !(s.y_min < s.y_max))
    fail("painted area: y_min {} must be less than y_max {} (m)", s.y_min, s.y_max);
  for (double a : {s.angle_min, s.angle_max})
    if (!std::isfinite(a) || a < 0 || a > 360)
      fail(
          "painted area: angle {} deg is outside 0 .. 360 (angles are measured from the lower "
          "vertical radius; angle_min > angle_max selects the sector through 0)",
          a);
  if (s.angle_min == s.angle_max)
    fail("painted area: angle range {} .. {} deg is empty", s.angle_min, s.angle_max);
  if (!std::isfinite(s.displacement_scale))
    fail("painted solution: displacement scale {} is not finite", s.displacement_scale);
}

bool inside_paint_area(const PaintSpec& spec, const Eigen::Vector3d& x, double tol) {
  if (x(1) < spec.y_min - tol || x(1) > spec.y_max + tol) return false;
  const double rho = std::hypot(x(0), x(2));
  if (rho <= tol) return true;  // on the axis: in every sector
  const double width = sector_width(spec), angle_tol = tol / rho;
  double d = std::fmod(mesh_angle(x(0), x(2)) - spec.angle_min * kDeg, kTwoPi);
  if (d < 0) d += kTwoPi;
  return d <= width + angle_tol || d >= kTwoPi - angle_tol;
}

PaintSurface select_paint_surface(const fem::Mesh& mesh, const PaintSpec& spec) {
  validate_paint_spec(spec);
  // Nodes on a bound (a section plane, a grid line) must count as inside despite rounding.
  const double tol = 1e-9 * std::max(mesh_size(mesh), 1e-300);

  std::vector<FaceRef> faces;
  for (std::int64_t e = 0; e < mesh.element_count(); ++e) {
    const auto* ids = mesh.connectivity.data() + mesh.offsets[static_cast<std::size_t>(e)];
    const bool hex = mesh.types[static_cast<std::size_t>(e)] == fem::ElementType::Hex8;
    const int nfaces = hex ? 6 : 5;
    for (int f = 0; f < nfaces; ++f) {
      const auto& local =
          hex ? kHexFaces[static_cast<std::size_t>(f)] : kWedgeFaces[static_cast<std::size_t>(f)];
      FaceRef r{{-1, -1, -1, -1}, static_cast<std::int32_t>(e), static_cast<std::int8_t>(f)};
      for (int k = 0; k < 4; ++k)
        r.key[static_cast<std::size_t>(k)] =
            local[static_cast<std::size_t>(k)] < 0 ? -1 : ids[local[static_cast<std::size_t>(k)]];
      std::sort(r.key.begin(), r.key.end());
      faces.push_back(r);
    }
  }
  std::sort(faces.begin(), faces.end(),
            [](const FaceRef& a, const FaceRef& b) { return a.key < b.key; });

  std::vector<std::int32_t> point_of(static_cast<std::size_t>(mesh.node_count()), -1);
  PaintSurface s;
  const double mid_angle = spec.angle_min * kDeg + sector_width(spec) / 2;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    const bool boundary = j == i + 1;
    const FaceRef r = faces[i];
    i = j;
    if (!boundary) continue;
    const auto* ids = mesh.connectivity.data() + mesh.offsets[static_cast<std::size_t>(r.element)];
    const bool hex = mesh.types[static_cast<std::size_t>(r.element)] == fem::ElementType::Hex8;
    const auto& local = hex ? kHexFaces[static_cast<std::size_t>(r.face)]
                            : kWedgeFaces[static_cast<std::size_t>(r.face)];
    std::vector<std::int32_t> face;
    for (int k : local)
      if (k >= 0) face.push_back(ids[k]);
    bool inside = true;
    for (auto n : face)
      inside = inside && inside_paint_area(spec, mesh.nodes.row(n).transpose(), tol);
    if (!inside) continue;

    // Outward normal by the right-hand rule: compare with element centroid → face centroid.
    const int nen = fem::nodes_per_element(mesh.types[static_cast<std::size_t>(r.element)]);
    Eigen::Vector3d ce = Eigen::Vector3d::Zero(), cf = Eigen::Vector3d::Zero();
    for (int k = 0; k < nen; ++k) ce += mesh.nodes.row(ids[k]).transpose() / nen;
    for (auto n : face) cf += mesh.nodes.row(n).transpose() / static_cast<double>(face.size());
    auto P = [&](std::size_t k) -> Eigen::Vector3d { return mesh.nodes.row(face[k]).transpose(); };
    const Eigen::Vector3d normal = face.size() == 3
                                       ? Eigen::Vector3d((P(1) - P(0)).cross(P(2) - P(0)))
                                       : Eigen::Vector3d((P(2) - P(0)).cross(P(3) - P(1)));
    if (normal.dot(cf - ce) < 0) std::reverse(face.begin(), face.end());

    for (auto n : face) {
      auto& p = point_of[static_cast<std::size_t>(n)];
      if (p < 0) {
        p = s.point_count();
        s.nodes.push_back(n);
        const double rho = std::hypot(mesh.nodes(n, 0), mesh.nodes(n, 2));
        s.node_angle.push_back(rho <= tol ? mid_angle
                                          : mesh_angle(mesh.nodes(n, 0), mesh.nodes(n, 2)));
      }
      s.face_points.push_back(p);
    }
    s.face_offsets.push_back(static_cast<std::int32_t>(s.face_points.size()));
  }
  if (s.face_count() == 0) fail_outside(mesh, spec, tol);
  return s;
}

PaintFrameValues paint_values(const fem::ReducedModel& model, const PaintSurface& surface,
                              const PaintSpec& spec, const Eigen::VectorXd& w,
                              const fem::StaticCorrection* correction,
                              const fem::QuasiStaticLoads* loads) {
  if ((correction == nullptr) != (loads == nullptr))
    fail("painted solution: a stress correction needs the loads of the frame, and back");
  const auto nn = model.mesh.node_count();
  const auto nm = model.shapes.cols();
  if (model.shapes.rows() != 3 * nn)
    fail("painted solution: reduced model has {} shape rows for {} nodes (expected {})",
         model.shapes.rows(), nn, 3 * nn);
  if (w.size() != nm)
    fail("painted solution: modal vector has {} entries, the reduced model has {} modes", w.size(),
         nm);
  const bool stress = !is_displacement(spec.component);
  if (stress && (model.stress.rows() != 6 * nn || model.stress.cols() != nm))
    fail(
        "painted solution: component {} needs stress modes (6 x {} nodes = {} rows, {} columns); "
        "the reduced model has {} x {}",
        paint_component_name(spec.component), nn, 6 * nn, nm, model.stress.rows(),
        model.stress.cols());

  PaintFrameValues v;
  const int np = surface.point_count();
  v.value.resize(np);
  v.displacement.resize(3, np);
  for (int p = 0; p < np; ++p) {
    const auto n = surface.nodes[static_cast<std::size_t>(p)];
    const Eigen::Vector3d u = model.shapes.middleRows(3 * Eigen::Index{n}, 3) * w;
    v.displacement.col(p) = u;
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // rows: the frame's axes in SC1
    if (spec.frame == PaintFrame::Cylindrical) {
      const double a = surface.node_angle[static_cast<std::size_t>(p)];
      R << -std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, -std::cos(a);
    }
    if (!stress) {
      const Eigen::Vector3d uf = R * u;
      const int c = static_cast<int>(spec.component) - static_cast<int>(PaintComponent::UX);
      v.value(p) = spec.component == PaintComponent::USUM ? u.norm() : uf(c);
      continue;
    }
    Eigen::Matrix<double, 6, 1> s6 = model.stress.middleRows(6 * Eigen::Index{n}, 6) * w;
    if (correction != nullptr) correction->add_at_node(n, *loads, s6.data());
    Eigen::Matrix3d t;
    t << s6(0), s6(3), s6(5), s6(3), s6(1), s6(4), s6(5), s6(4), s6(2);
    const Eigen::Matrix3d tf = R * t * R.transpose();
    const std::array<double, 6> sf{tf(0, 0), tf(1, 1), tf(2, 2), tf(0, 1), tf(1, 2), tf(0, 2)};
    double p1, p2, p3, vm;
    switch (spec.component) {
      case PaintComponent::SX:
        v.value(p) = sf[0];
        break;
      case PaintComponent::SY:
        v.value(p) = sf[1];
        break;
      case PaintComponent::SZ:
        v.value(p) = sf[2];
        break;
      case PaintComponent::TXY:
        v.value(p) = sf[3];
        break;
      case PaintComponent::TYZ:
        v.value(p) = sf[4];
        break;
      case PaintComponent::TXZ:
        v.value(p) = sf[5];
        break;
      default:
        principal_stresses(sf.data(), p1, p2, p3, vm);
        v.value(p) = spec.component == PaintComponent::P1   ? p1
                     : spec.component == PaintComponent::P2 ? p2
                     : spec.component == PaintComponent::P3 ? p3
                                                            : vm;
    }
  }
  return v;
}

std::string write_painted_solution(const fem::ReducedModel& model, const PaintSpec& spec,
                                   const std::vector<double>& times,
                                   const std::vector<Eigen::VectorXd>& modal,
                                   const std::string& dir, const std::string& name,
                                   const fem::StaticCorrection* correction,
                                   const std::vector<fem::QuasiStaticLoads>* loads) {
  if (correction != nullptr && (loads == nullptr || loads->size() != modal.size()))
    fail("painted solution: the stress correction needs the loads of each of the {} frames",
         modal.size());
  if (name.empty() || name.find('/') != std::string::npos)
    fail("painted solution: name '{}' must be a non-empty file stem without '/'", name);
  if (times.size() != modal.size())
    fail("painted solution: {} times but {} modal vectors", times.size(), modal.size());
  if (times.empty()) fail("painted solution '{}': no frames to write", name);
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]))
      fail("painted solution: time {} of frame {} is not finite", times[k], k);
    if (modal[k].size() != model.shapes.cols())
      fail(
          "painted solution: modal vector of frame {} (t = {} s) has {} entries, the reduced "
          "model has {} modes",
          k, times[k], modal[k].size(), model.shapes.cols());
  }
  const PaintSurface surface = select_paint_surface(model.mesh, spec);

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    fail("painted solution: cannot create output directory '{}': {}", dir,
         ec ? ec.message() : "a file of that name exists");

  const auto base = std::filesystem::path(dir);
  std::string collection;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string file = fmt::format("{}_{:04d}.vtu", name, k);
    write_vtu((base / file).string(), model.mesh, surface, spec,
              paint_values(model, surface, spec, modal[k], correction,
                           correction != nullptr ? &(*loads)[k] : nullptr));
    collection += fmt::format("<DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                              times[k], file);
  }
  const std::string pvd = (base / (name + ".pvd")).string();
  std::ofstream out(pvd);
  if (!out) fail("{}: cannot open for writing", pvd);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<Collection>\n"
      << collection << "</Collection>\n</VTKFile>\n";
  out.close();
  if (!out) fail("{}: write error", pvd);
  return pvd;
}

}  // namespace flexrail::body
