#pragma once
// The parametric wheelset (data/wheelsets/*.yaml): axle, two identical wheels placed
// symmetrically about the wheelset centre, the wheel profile that forms tread and flange, and
// the mesh controls. Lengths in metres, lateral positions y in SC1 for the left wheel (+Y); the
// right wheel is the mirror image. See docs/fem-mesh.md for the file format.
#include <functional>
#include <string>

#include "solver/fem/mesh.hpp"

namespace flexrail::fem {

// The wheel profile as the mesher sees it: the tread radius minus the running-circle radius r,
// as a function of the lateral offset u from the running-circle point K, u < 0 toward the
// flange (inboard), u > 0 toward the field side. Defined on [u_min, u_max].
struct TreadCurve {
  std::function<double(double)> height;
  double u_min = 0, u_max = 0;
  std::string source;  // "S1002" or the profile file, for messages
};

struct AxleSegment {
  double diameter = 0;
  double length = 0;
};

// Element sizes of the section mesh and the angle step of the revolve.
struct WheelsetMeshOptions {
  double step_deg = 2.0;      // Δα
  double axle_size = 0.050;   // target edge length in the axle (m)
  double wheel_size = 0.020;  // in hub and web (and the rim, radially)
  double tread_size = 0.010;  // lateral edge length along the tread and flange
};

struct WheelsetGeometry {
  std::string name;
  std::string file;  // where it was read from, for messages

  double running_radius = 0;  // r
  double semi_base = 0;       // L/2: lateral position of K

  double axle_length = 0;  // end face to end face
  AxleSegment journal, dust_guard, wheel_seat;
  double body_diameter = 0;            // between the wheel seats
  double bearing_centre_distance = 0;  // between the two bearing centres
  double bearing_width = 0;            // journal length the bearing's inner ring covers

  double hub_diameter = 0;  // outer diameter; the hub sits centred on the wheel seat
  double hub_length = 0;
  double web_thickness = 0;
  double web_offset = 0;  // web mid-plane from the rim centre, positive toward the field side
  double rim_inner_diameter = 0;
  double rim_width = 0;
  double rim_inner_face = 0;  // y of the rim's inner (flange-back) face; back-to-back / 2

  std::string profile;  // "S1002" or the resolved profile file path
  TreadCurve tread;

  Material material;
  WheelsetMeshOptions mesh;

  // Derived lateral positions of the left wheel side (y > 0).
  double axle_end() const { return axle_length / 2; }
  double journal_inner() const { return axle_end() - journal.length; }
  double wheel_seat_outer() const { return journal_inner() - dust_guard.length; }
  double wheel_seat_inner() const { return wheel_seat_outer() - wheel_seat.length; }
  double hub_inner() const { return 0.5 * (wheel_seat_inner() + wheel_seat_outer() - hub_length); }
  double hub_outer() const { return hub_inner() + hub_length; }
  double rim_outer_face() const { return rim_inner_face + rim_width; }
  double web_centre() const { return rim_inner_face + 0.5 * rim_width + web_offset; }
  double bearing_centre() const { return bearing_centre_distance / 2; }
};

// Read and check a wheelset file. Every key is required (no silent defaults) except `mesh`,
// whose keys default to WheelsetMeshOptions; throws flexrail::Error naming the file, the key,
// its line, the value and what was expected.
WheelsetGeometry read_wheelset(const std::string& path);

// The consistency rules read_wheelset applies (parts that overlap as a wheelset must, K on the
// tread, the profile covering the rim width, radii increasing outward, ...), for geometries
// built in code. Throws flexrail::Error naming the rule and the values.
void validate_wheelset(const WheelsetGeometry& g);

}  // namespace flexrail::fem
