#pragma once
// Wheelset variables (manual 28.6.1, table 28.2): flexible displacement, velocity and
// acceleration of a sensor node, and its stresses, in the local, cylindrical or an auxiliary
// coordinate system, in the Lagrange sense (the material point) or the Euler sense (the point of
// space K0 where the node was at t = 0, fixed in the intermediate non-spinning frame SC_c).
//
// Table 28.2: with a rotating mesh (Lagrange model) a Lagrange variable is the node's own modal
// matrix row and an Euler variable is interpolated between the two sections around K0; with a
// non-rotating mesh (Euler model) it is the other way round. Interpolation is linear in angle on
// cylindrical components (as the profile kinematics, 28.3.3.1).
//
// Frames: "local" is SC1 for a Lagrange variable and SC_c (SC1 turned back by the spin since
// t = 0, so that a steady field reads constant) for an Euler variable; "cylindrical" is X
// tangential, Y lateral, Z radial at the evaluated point; an auxiliary system is given by its
// axes in SC1 (a rotation matrix whose columns are the axes).
// Sensor nodes are numbered from 1, as in the exported .inp/.msh mesh files.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "solver/fem/reduced_model.hpp"
#include "solver/fem/static_correction.hpp"

namespace flexrail::body {

enum class Quantity { Displacement, Velocity, Acceleration, Stress };
enum class Component { X, Y, Z, SX, SY, SZ, TXY, TYZ, TXZ, P1, P2, P3, PEQV };
enum class Sense { Lagrange, Euler };
enum class MeshModel { Rotating, NonRotating };  // Lagrange model, Euler model
enum class FrameKind { Local, Cylindrical, Auxiliary };

struct CoordinateFrame {
  FrameKind kind = FrameKind::Local;
  std::string name = "local";
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // auxiliary: columns are its axes in SC1
};

struct VariableSpec {
  std::string wheelset = "FlexWSet1_wheelset";  // 'FlexWSet' + index + '_' + name
  int node = 0;                                 // 1-based sensor node
  Quantity quantity = Quantity::Displacement;
  Component component = Component::Z;
  Sense sense = Sense::Lagrange;
  CoordinateFrame frame;
};

Quantity parse_quantity(const std::string& s);    // displacement|velocity|acceleration|stress
Component parse_component(const std::string& s);  // x y z SX SY SZ TXY TYZ TXZ P1 P2 P3 PEQV
Sense parse_sense(const std::string& s);          // lagrange|euler (or L|E)

// The manual's identifier, e.g. FlexWSet1_AS4FlexWSet:r14372z-L (r, v, a; stresses use 's'
// followed by the component name, e.g. FlexWSet1_ws:s14372SX-E), and its description.
std::string identifier(const VariableSpec& v);
std::string description(const VariableSpec& v);
std::string unit(const VariableSpec& v);

// The layout pattern points (fem::StaticCorrection) of the stress variables among specs: the
// pattern of each sensor node (for a node on the axis, the pattern point it is).
std::vector<int> stress_sensor_patterns(const fem::ReducedModel& model,
                                        const std::vector<VariableSpec>& specs);

// Principal stresses (descending) and von Mises of a stress tensor given as SX SY SZ TXY TYZ TXZ.
void principal_stresses(const double s[6], double& p1, double& p2, double& p3, double& von_mises);

class VariableEvaluator {
 public:
  VariableEvaluator(const fem::ReducedModel& model, MeshModel mesh_model);
  // Validates the spec (node range, quantity/component pairing, orthonormal auxiliary axes) and
  // returns its index.
  int add(const VariableSpec& spec);
  const std::vector<VariableSpec>& specs() const { return specs_; }

  // Value of variable i. turned: with a rotating mesh, the spin angle turned since t = 0
  // (β(t) − β(0)); with a non-rotating mesh, the total material rotation since t = 0 that the
  // remaps have moved through the mesh. w, wd, wdd: modal coordinates, rates, accelerations.
  // loads: with a static correction set, the quasi-static loads of the instant, whose residual
  // response (fem/static_correction.hpp) is added to the stress tensor at every node the variable
  // reads, before the frame change and P1 P2 P3 PEQV; nullptr adds nothing.
  double value(int i, double turned, const double* w, const double* wd, const double* wdd,
               const fem::QuasiStaticLoads* loads = nullptr) const;
  // The residual stress of the tread and body loads for the stress variables (null: none). It
  // must hold the pattern point of every stress variable (stress_sensor_patterns) and outlive
  // this evaluator.
  void set_static_correction(const fem::StaticCorrection* correction);

 private:
  struct Sensor {
    int node;          // 0-based
    int section = -1;  // section of the node's first occurrence, -1 for axis nodes
    int pattern = -1;
  };
  const fem::ReducedModel& model_;
  MeshModel mesh_model_;
  std::vector<VariableSpec> specs_;
  std::vector<Sensor> sensors_;
  std::vector<int> node_section_, node_pattern_;
  const fem::StaticCorrection* correction_ = nullptr;
  void field(const Sensor& s, double offset, Quantity q, const double* u,
             const fem::QuasiStaticLoads* loads, double out[6], double& angle) const;
};

}  // namespace flexrail::body
