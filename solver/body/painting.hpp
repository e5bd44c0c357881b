#pragma once
// Painted solution (manual 28.6.1 "Drawing"): one displacement or stress component over an area
// of the wheelset surface, written as a VTK time series (one .vtu UnstructuredGrid per frame and
// a .pvd collection) that ParaView opens and animates.
//
// The area is given in material coordinates of the rotating mesh: a lateral range y_min..y_max
// and a sector φ_min..φ_max in degrees measured from the lower vertical radius (the angle α of
// revolved_layout.hpp). As in the manual, both angles lie in [0, 360]; φ_min > φ_max selects the
// sector that wraps through 0 (from φ_min up to 360 and on from 0 to φ_max).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/fem/mesh.hpp"
#include "solver/fem/reduced_model.hpp"
#include "solver/fem/static_correction.hpp"

namespace flexrail::body {

// Displacements UX UY UZ and their magnitude USUM; stresses SX..TXZ, the principal stresses
// P1 ≥ P2 ≥ P3 and the von Mises equivalent PEQV.
enum class PaintComponent { UX, UY, UZ, USUM, SX, SY, SZ, TXY, TYZ, TXZ, P1, P2, P3, PEQV };

// Local: SC1 components. Cylindrical (manual fig. 28.30): X tangential, Y lateral, Z radial, with
// e_t = (−cos α, 0, sin α), e_y = (0, 1, 0), e_r = (−sin α, 0, −cos α) at the node's angle α.
enum class PaintFrame { Local, Cylindrical };

// "UX", "sx", "PEQV", ... (case-insensitive); throws flexrail::Error listing the valid names.
PaintComponent parse_paint_component(const std::string& name);
const char* paint_component_name(PaintComponent c);

struct PaintSpec {
  PaintComponent component = PaintComponent::PEQV;
  PaintFrame frame = PaintFrame::Local;
  double y_min = 0, y_max = 0;            // m, lateral range of the area
  double angle_min = 0, angle_max = 360;  // degrees in [0, 360] from the lower vertical radius
  // Points of each frame are drawn at x + displacement_scale · u (0: the undeformed shape; the
  // displacement field is written either way for ParaView's Warp By Vector).
  double displacement_scale = 0;
};

// Throws flexrail::Error unless y_min < y_max, both angles are in [0, 360] and differ, and the
// scale is finite.
void validate_paint_spec(const PaintSpec& spec);

// Is a node at (x, y, z) in SC1 inside the area? Nodes on the axle axis (ρ = 0) have no angle and
// count as inside every sector; `tolerance` (m) widens the bounds so nodes lying exactly on them
// are in.
bool inside_paint_area(const PaintSpec& spec, const Eigen::Vector3d& x, double tolerance);

// The painted surface: the boundary faces of the mesh (faces of a hex8 or wedge6 that belong to
// one element only) whose nodes are all inside the area, ordered with the outward normal by the
// right-hand rule, on a compact node numbering.
struct PaintSurface {
  std::vector<std::int32_t> nodes;  // mesh node id of each surface point
  std::vector<std::int32_t> face_offsets{0};
  std::vector<std::int32_t> face_points;  // surface point indices, 3 or 4 per face
  std::vector<double> node_angle;         // rad, α used for the cylindrical frame per point

  int point_count() const { return static_cast<int>(nodes.size()); }
  int face_count() const { return static_cast<int>(face_offsets.size()) - 1; }
};

// Throws flexrail::Error (naming the mesh's y and angle extents) if no face lies in the area.
PaintSurface select_paint_surface(const fem::Mesh& mesh, const PaintSpec& spec);

// The painted component at every surface point for modal coordinates w (size nm), plus the
// displacement in SC1 (3 x points). Throws if w does not have nm entries.
struct PaintFrameValues {
  Eigen::VectorXd value;
  Eigen::Matrix3Xd displacement;
};
// correction, loads: the static correction of the stresses (fem/static_correction.hpp) and the
// quasi-static loads of the frame; both or neither (a stress component then takes the residual
// stress of the loads at every surface point before the frame change and P1 P2 P3 PEQV; the
// displacements are not corrected).
PaintFrameValues paint_values(const fem::ReducedModel& model, const PaintSurface& surface,
                              const PaintSpec& spec, const Eigen::VectorXd& w,
                              const fem::StaticCorrection* correction = nullptr,
                              const fem::QuasiStaticLoads* loads = nullptr);

// Writes <dir>/<name>_NNNN.vtu for frame NNNN (from 0000) and <dir>/<name>.pvd listing every
// frame with its time; creates dir (and parents). times and modal have one entry per frame.
// Returns the path of the .pvd. Throws on a wrong-size modal vector or an unwritable directory.
// With a correction, loads holds one entry per frame (paint_values).
std::string write_painted_solution(const fem::ReducedModel& model, const PaintSpec& spec,
                                   const std::vector<double>& times,
                                   const std::vector<Eigen::VectorXd>& modal,
                                   const std::string& dir, const std::string& name,
                                   const fem::StaticCorrection* correction = nullptr,
                                   const std::vector<fem::QuasiStaticLoads>* loads = nullptr);

}  // namespace flexrail::body
