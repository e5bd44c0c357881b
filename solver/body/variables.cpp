#include "solver/body/variables.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "common/error.hpp"

namespace flexrail::body {

Quantity parse_quantity(const std::string& s) {
  if (s == "displacement") return Quantity::Displacement;
  if (s == "velocity") return Quantity::Velocity;
  if (s == "acceleration") return Quantity::Acceleration;
  if (s == "stress") return Quantity::Stress;
  fail("unknown variable quantity '{}' (expected displacement, velocity, acceleration or stress)",
       s);
}

Component parse_component(const std::string& s) {
  static const char* names[] = {"x",   "y",   "z",  "SX", "SY", "SZ",  "TXY",
                                "TYZ", "TXZ", "P1", "P2", "P3", "PEQV"};
  for (int i = 0; i < 13; ++i)
    if (s == names[i] ||
        (i < 3 && s.size() == 1 && std::toupper(s[0]) == std::toupper(names[i][0])))
      return static_cast<Component>(i);
  fail(
      "unknown variable component '{}' (expected x, y, z, SX, SY, SZ, TXY, TYZ, TXZ, P1, P2, P3 or "
      "PEQV)",
      s);
}

Sense parse_sense(const std::string& s) {
  if (s == "lagrange" || s == "L") return Sense::Lagrange;
  if (s == "euler" || s == "E") return Sense::Euler;
  fail("unknown calculation approach '{}' (expected lagrange or euler)", s);
}

namespace {
const char* component_name(Component c) {
  static const char* names[] = {"x",   "y",   "z",  "SX", "SY", "SZ",  "TXY",
                                "TYZ", "TXZ", "P1", "P2", "P3", "PEQV"};
  return names[static_cast<int>(c)];
}
bool is_vector_component(Component c) {
  return c == Component::X || c == Component::Y || c == Component::Z;
}
}  // namespace

std::string identifier(const VariableSpec& v) {
  const char type = v.quantity == Quantity::Displacement   ? 'r'
                    : v.quantity == Quantity::Velocity     ? 'v'
                    : v.quantity == Quantity::Acceleration ? 'a'
                                                           : 's';
  return fmt::format("{}:{}{}{}-{}", v.wheelset, type, v.node, component_name(v.component),
                     v.sense == Sense::Lagrange ? 'L' : 'E');
}

std::string description(const VariableSpec& v) {
  static const char* what[] = {"Flexible displacement", "Flexible velocity",
                               "Flexible acceleration", "Stress"};
  const char* frame = v.frame.kind == FrameKind::Local         ? "Local SC of subsystem"
                      : v.frame.kind == FrameKind::Cylindrical ? "Cylindrical"
                                                               : v.frame.name.c_str();
  return fmt::format(
      "{}: {}, Node={}, {} {} ({}), relative to SC \"{}\"", v.wheelset,
      what[static_cast<int>(v.quantity)], v.node,
      is_vector_component(v.component) ? "projection" : "component",
      is_vector_component(v.component)
          ? std::string(1, static_cast<char>(std::toupper(component_name(v.component)[0])))
          : std::string(component_name(v.component)),
      v.sense == Sense::Lagrange ? "Lagrange" : "Euler", frame);
}

std::string unit(const VariableSpec& v) {
  switch (v.quantity) {
    case Quantity::Displacement:
      return "m";
    case Quantity::Velocity:
      return "m/s";
    case Quantity::Acceleration:
      return "m/s^2";
    case Quantity::Stress:
      return "Pa";
  }
  return "";
}

void principal_stresses(const double s[6], double& p1, double& p2, double& p3, double& von_mises) {
  Eigen::Matrix3d t;
  t << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(t, Eigen::EigenvaluesOnly);  // closed form for 3x3, ascending
  p1 = es.eigenvalues()(2), p2 = es.eigenvalues()(1), p3 = es.eigenvalues()(0);
  // From the components rather than the eigenvalues: exact for pure shear or hydrostatic states.
  von_mises = std::sqrt(0.5 * ((s[0] - s[1]) * (s[0] - s[1]) + (s[1] - s[2]) * (s[1] - s[2]) +
                               (s[2] - s[0]) * (s[2] - s[0])) +
                        3 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

VariableEvaluator::VariableEvaluator(const fem::ReducedModel& model, MeshModel mesh_model)
    : model_(model), mesh_model_(mesh_model) {
  const auto n = static_cast<std::size_t>(model.mesh.node_count());
  node_section_.assign(n, -1);
  node_pattern_.assign(n, -1);
  const auto& lay = model.layout;
  for (int s = 0; s < lay.section_count; ++s)
    for (int p = 0; p < lay.pattern_size(); ++p) {
      const auto node = static_cast<std::size_t>(lay.node(s, p));
      if (node < n && node_section_[node] < 0 && lay.pattern_rho[static_cast<std::size_t>(p)] > 0)
        node_section_[node] = s, node_pattern_[node] = p;
    }
}

void VariableEvaluator::set_static_correction(const fem::StaticCorrection* correction) {
  if (correction != nullptr)
    for (std::size_t i = 0; i < specs_.size(); ++i)
      if (specs_[i].quantity == Quantity::Stress && !correction->covers(sensors_[i].node))
        fail("variable {}: the stress correction does not hold its node's pattern point",
             identifier(specs_[i]));
  correction_ = correction;
}

std::vector<int> stress_sensor_patterns(const fem::ReducedModel& model,
                                        const std::vector<VariableSpec>& specs) {
  std::vector<std::int32_t> nodes;
  for (const auto& v : specs)
    if (v.quantity == Quantity::Stress) nodes.push_back(v.node - 1);
  return fem::StaticCorrection::patterns_of(model, nodes);
}

int VariableEvaluator::add(const VariableSpec& spec) {
  const auto n = model_.mesh.node_count();
  if (spec.node < 1 || spec.node > n)
    fail("variable {}: sensor node {} is outside the mesh's nodes 1..{}", identifier(spec),
         spec.node, n);
  if ((spec.quantity == Quantity::Stress) == is_vector_component(spec.component))
    fail("variable {}: component {} does not belong to a {}", identifier(spec),
         component_name(spec.component),
         spec.quantity == Quantity::Stress ? "stress (SX..TXZ, P1..P3, PEQV)" : "vector (x, y, z)");
  if (spec.quantity == Quantity::Stress && model_.stress.rows() != 6 * n)
    fail("variable {}: the reduced model holds no stress modes", identifier(spec));
  if (spec.frame.kind == FrameKind::Auxiliary &&
      (spec.frame.axes.transpose() * spec.frame.axes - Eigen::Matrix3d::Identity()).norm() > 1e-9)
    fail("variable {}: auxiliary system '{}' axes are not orthonormal", identifier(spec),
         spec.frame.name);
  Sensor s{spec.node - 1};
  s.section = node_section_[static_cast<std::size_t>(s.node)];
  s.pattern = node_pattern_[static_cast<std::size_t>(s.node)];
  const bool needs_interpolation =
      (mesh_model_ == MeshModel::Rotating) == (spec.sense == Sense::Euler);
  if (needs_interpolation && s.section < 0 && model_.layout.section_count > 0) {
    // A node on the axis is the same point in every section: its own row is exact.
  } else if (needs_interpolation && model_.layout.section_count == 0) {
    fail("variable {}: the {} sense needs the revolved-mesh layout, which this reduced model lacks",
         identifier(spec), spec.sense == Sense::Euler ? "Euler" : "Lagrange");
  }
  specs_.push_back(spec);
  sensors_.push_back(s);
  return static_cast<int>(specs_.size()) - 1;
}

namespace {
Eigen::Matrix3d cylindrical_axes(double a) {  // columns e_t, e_y, e_r in SC1 (wheel_surface.hpp)
  Eigen::Matrix3d r;
  r << -std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, -std::cos(a);
  return r;
}
Eigen::Matrix3d rotation_y(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
}  // namespace

// The field (vector in out[0..2] or stress tensor in out[0..5]) at the node's pattern point and
// mesh angle α_node + offset, in SC1 components; angle receives that mesh angle.
void VariableEvaluator::field(const Sensor& s, double offset, Quantity q, const double* u,
                              const fem::QuasiStaticLoads* loads, double out[6],
                              double& angle) const {
  const int nm = model_.mode_count();
  const Eigen::MatrixXd& rows = q == Quantity::Stress ? model_.stress : model_.shapes;
  const int dim = q == Quantity::Stress ? 6 : 3;
  const bool correct = q == Quantity::Stress && correction_ != nullptr && loads != nullptr;
  auto node_value = [&](int node, double v[6]) {
    for (int c = 0; c < dim; ++c) {
      double acc = 0;
      for (int k = 0; k < nm; ++k) acc += rows(dim * node + c, k) * u[k];
      v[c] = acc;
    }
    if (correct) correction_->add_at_node(node, *loads, v);
  };
  const auto& lay = model_.layout;
  if (offset == 0.0 || s.section < 0) {
    node_value(s.node, out);
    angle = s.section < 0 ? 0.0 : s.section * lay.step;
    return;
  }
  angle = s.section * lay.step + offset;
  double a = angle / lay.step;
  a -= lay.section_count * std::floor(a / lay.section_count);
  int j = static_cast<int>(std::floor(a));
  double b = a - j;
  if (j >= lay.section_count) j = 0, b = 0;
  const int j1 = (j + 1) % lay.section_count;
  double v0[6], v1[6];
  node_value(lay.node(j, s.pattern), v0);
  node_value(lay.node(j1, s.pattern), v1);
  // Cylindrical components in each node's own section frame, interpolated, then back to SC1 at
  // the evaluated angle.
  const Eigen::Matrix3d r0 = cylindrical_axes(j * lay.step), r1 = cylindrical_axes(j1 * lay.step);
  const Eigen::Matrix3d re = cylindrical_axes(angle);
  if (dim == 3) {
    const Eigen::Vector3d c = (1 - b) * (r0.transpose() * Eigen::Vector3d(v0[0], v0[1], v0[2])) +
                              b * (r1.transpose() * Eigen::Vector3d(v1[0], v1[1], v1[2]));
    const Eigen::Vector3d x = re * c;
    for (int i = 0; i < 3; ++i) out[i] = x(i);
  } else {
    auto tensor = [](const double v[6]) {
      Eigen::Matrix3d t;
      t << v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2];
      return t;
    };
    const Eigen::Matrix3d c =
        (1 - b) * (r0.transpose() * tensor(v0) * r0) + b * (r1.transpose() * tensor(v1) * r1);
    const Eigen::Matrix3d x = re * c * re.transpose();
    out[0] = x(0, 0), out[1] = x(1, 1), out[2] = x(2, 2), out[3] = x(0, 1), out[4] = x(1, 2),
    out[5] = x(0, 2);
  }
}

double VariableEvaluator::value(int i, double turned, const double* w, const double* wd,
                                const double* wdd, const fem::QuasiStaticLoads* loads) const {
  const VariableSpec& spec = specs_[static_cast<std::size_t>(i)];
  const Sensor& s = sensors_[static_cast<std::size_t>(i)];
  const double* u = spec.quantity == Quantity::Velocity       ? wd
                    : spec.quantity == Quantity::Acceleration ? wdd
                                                              : w;
  // Mesh-angle offset of the evaluated point from the node (table 28.2).
  double offset = 0.0;
  if (mesh_model_ == MeshModel::Rotating && spec.sense == Sense::Euler) offset = -turned;
  if (mesh_model_ == MeshModel::NonRotating && spec.sense == Sense::Lagrange) offset = turned;
  double f[6];
  double angle = 0;
  field(s, offset, spec.quantity, u, loads, f, angle);
  // Express in the requested frame. For an Euler variable "local" means SC_c, which is SC1
  // turned back by the spin since t = 0 (rotating mesh only: a non-rotating mesh is SC_c).
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  if (spec.frame.kind == FrameKind::Cylindrical) axes = cylindrical_axes(angle);
  if (spec.frame.kind == FrameKind::Auxiliary) axes = spec.frame.axes;
  if (spec.frame.kind != FrameKind::Cylindrical) {
    if (mesh_model_ == MeshModel::Rotating && spec.sense == Sense::Euler)
      axes = rotation_y(-turned) * axes;
    if (mesh_model_ == MeshModel::NonRotating && spec.sense == Sense::Lagrange)
      axes = rotation_y(turned) * axes;
  }
  if (spec.quantity != Quantity::Stress) {
    const Eigen::Vector3d x = axes.transpose() * Eigen::Vector3d(f[0], f[1], f[2]);
    return x(static_cast<int>(spec.component));
  }
  Eigen::Matrix3d t;
  t << f[0], f[3], f[5], f[3], f[1], f[4], f[5], f[4], f[2];
  const Eigen::Matrix3d c = axes.transpose() * t * axes;
  const double comp[6] = {c(0, 0), c(1, 1), c(2, 2), c(0, 1), c(1, 2), c(0, 2)};
  const int k = static_cast<int>(spec.component) - static_cast<int>(Component::SX);
  if (k < 6) return comp[k];
  double p1, p2, p3, vm;
  principal_stresses(comp, p1, p2, p3, vm);
  return k == 6 ? p1 : k == 7 ? p2 : k == 8 ? p3 : vm;
}

}  // namespace flexrail::body
