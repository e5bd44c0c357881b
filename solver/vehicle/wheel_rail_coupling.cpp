// Wheel–rail forces on a wheelset over W lanes: table lookup, Hertz, creepages, creep forces,
// and for a flexible wheelset the profile motion, the contact point's flexible velocity and the
// modal projection of the contact forces (manual 28.3.2–28.3.3.1).
#include "solver/vehicle/wheel_rail_coupling.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "common/error.hpp"
#include "kernels/contact/creep_forces.hpp"
#include "kernels/contact/geometry_lookup.hpp"
#include "kernels/contact/hertz.hpp"

namespace flexrail::vehicle {

namespace {
// Creepages below this rolling speed are not meaningful (creepage.hpp asks the caller for a
// floor); the same floor as `contact solve`.
constexpr double kMinRollingSpeed = 0.01;

// Section frame at mesh angle α (kernels/body/wheel_surface.hpp), body components.
struct SectionFrame {
  Eigen::Vector3d et, ey, er;
};
SectionFrame section_frame(double alpha) {
  return {Eigen::Vector3d(-std::cos(alpha), 0, std::sin(alpha)), Eigen::Vector3d(0, 1, 0),
          Eigen::Vector3d(-std::sin(alpha), 0, -std::cos(alpha))};
}
}  // namespace

RigidWheelRailContact::RigidWheelRailContact(const contact::WheelsetTrack& track,
                                             const contact::CreepModel& creep, double friction,
                                             const contact::ContactTableOptions& table)
    : RigidWheelRailContact(track, creep, friction,
                            std::make_shared<const std::array<contact::ContactTable, 2>>(
                                contact::ContactTable::for_wheelset(track, table))) {}

RigidWheelRailContact::RigidWheelRailContact(
    const contact::WheelsetTrack& track, const contact::CreepModel& creep, double friction,
    std::shared_ptr<const std::array<contact::ContactTable, 2>> tables)
    : track_(track), creep_(creep), friction_(friction), tables_(std::move(tables)) {
  if (!(friction > 0 && friction <= 2))
    fail("wheel-rail friction coefficient {}: expected 0 < mu <= 2", friction);
}

RigidWheelRailContact RigidWheelRailContact::with_friction(double friction) const {
  return RigidWheelRailContact(track_, creep_, friction, tables_);
}

template <int W>
void add_force_at_body_point(body::BodyLoads<W>& loads, int l, const Eigen::Matrix3d& a,
                             const Eigen::Vector3d& point_body, const Eigen::Vector3d& force) {
  const Eigen::Vector3d fb = a.transpose() * force;
  const Eigen::Vector3d tb = point_body.cross(fb);
  for (int i = 0; i < 3; ++i) {
    loads.force[i * W + l] += fb(i);
    loads.torque[i * W + l] += tb(i);
  }
}

template <int W>
void RigidWheelRailContact::evaluate(const double* y, int nm, WheelRailForces<W>& out,
                                     body::BodyLoads<W>& loads) const {
  // Straight track, rails at rest: the rails' frame is the global frame.
  auto at = [&](int index, int l) { return y[index * W + l]; };
  ContactKinematics<W> kin;
  for (int l = 0; l < W; ++l) {
    const auto ul = static_cast<std::size_t>(l);
    kin.a[ul] = body::orientation(at(3, l), at(4, l), at(5, l));
    const Eigen::Vector3d wg =
        kin.a[ul] * Eigen::Vector3d(at(9 + nm, l), at(10 + nm, l), at(11 + nm, l));
    kin.omega.x[l] = wg(0);
    kin.omega.y[l] = wg(1);
    kin.omega.z[l] = wg(2);
    kin.vel.x[l] = at(6 + nm, l);
    kin.vel.y[l] = at(7 + nm, l);
    kin.vel.z[l] = at(8 + nm, l);
    kin.ry[l] = at(1, l);
    kin.rz[l] = at(2, l);
    kin.yaw[l] = at(3, l);
    kin.roll[l] = at(4, l);
  }
  evaluate<W>(kin, nullptr, nullptr, out, loads);
}

template <int W>
void RigidWheelRailContact::evaluate(const ContactKinematics<W>& kin, const FlexibleWheels* flex,
                                     const FlexibleWheelState<W>* fstate, WheelRailForces<W>& out,
                                     body::BodyLoads<W>& loads) const {
  using namespace contact;
  if (flex != nullptr && fstate == nullptr)
    fail("wheel-rail contact: flexible wheels need a state");
  Lane<W> rolling_speed;
  for (int l = 0; l < W; ++l) rolling_speed[l] = std::abs(kin.vel.x[l]);
  // Resultant per lane in rails'-frame components, about the wheelset origin.
  Vec3Lanes<W> force{}, torque{};
  for (Side s : {kLeft, kRight}) {
    const double side = s == kLeft ? 1.0 : -1.0;
    GeometryQuery<W> q{};
    // Flexible wheel: the profile frame's motion at the contact section, turned into the rails'
    // frame (δR, and the rotation δα about e_t whose X component is a roll of the profile).
    std::array<SectionFrame, W> sf;
    std::array<Eigen::Vector3d, W> profile_shift;
    if (flex != nullptr) {
      double motion[4 * W];
      kernels::profile_motion<W>(flex->motion[s], fstate->mesh_angle[s].v.data(), fstate->w,
                                 motion);
      for (int l = 0; l < W; ++l) {
        const auto ul = static_cast<std::size_t>(l);
        sf[ul] = section_frame(fstate->mesh_angle[s][l]);
        const Eigen::Vector3d d_body =
            motion[l] * sf[ul].et + motion[W + l] * sf[ul].ey + motion[2 * W + l] * sf[ul].er;
        profile_shift[ul] = kin.a[ul] * d_body;
        const Eigen::Vector3d rot = kin.a[ul] * (motion[3 * W + l] * sf[ul].et);
        q.extra_shift[l] = side * profile_shift[ul].y();
        q.extra_approach[l] = -profile_shift[ul].z();
        q.extra_roll[l] = side * rot.x();
      }
    }
    // A rolled rail (inertial rail): the wheel's pose in the rail's own frame, turned by the
    // rail's roll about its profile origin (pair coordinates mirror the right side, so the roll
    // there is side θ). On a massless rail θ = 0 and this is the unturned pose exactly. The
    // flexible profile offsets above stay in the rails' frame (µm × mrad: second order).
    std::array<double, W> rail_c, rail_s;
    for (int l = 0; l < W; ++l) {
      const double dy = kin.ry[l] - kin.rail_dy[s][l];
      const PairPose pose = track_.pair_pose(s, dy, kin.roll[l]);
      const double h = track_.wheel_origin_height(s, kin.rz[l] - kin.rail_dz[s][l], kin.roll[l]);
      const double th = side * kin.rail_roll[s][l];
      const auto ul = static_cast<std::size_t>(l);
      rail_c[ul] = std::cos(th);
      rail_s[ul] = std::sin(th);
      q.shift[l] = pose.shift * rail_c[ul] + h * rail_s[ul];
      q.roll[l] = pose.roll - th;
      q.height[l] = h * rail_c[ul] - pose.shift * rail_s[ul];
      q.yaw[l] = side * kin.yaw[l];
    }
    GeometryResult<W> g;
    lookup_geometry<W>((*tables_)[s].view(), q, g);
    out.out_of_range[s] = g.out_of_range;
    out.q[s] = Lane<W>{};
    out.y[s] = Lane<W>{};
    out.rail_moment[s] = Lane<W>{};
    for (int k = 0; k < kPatchSlots; ++k) {
      const PatchGeometry<W>& p = g.patch[static_cast<std::size_t>(k)];
      HertzPatch<W> h;
      hertz_from_penetration<W>(creep_.elasticity, p.curvature_sum_x, p.curvature_sum_y,
                                p.penetration, h);
      ContactFrameLanes<W> f{};
      ContactMotion<W> m{};
      Vec3Lanes<W> r;
      // Contact point from the rail's profile origin, rails' frame, pair coordinates.
      std::array<double, W> ly, lz;
      for (int l = 0; l < W; ++l) {
        const auto ul = static_cast<std::size_t>(l);
        ly[ul] = p.rail_y[l] * rail_c[ul] - p.rail_z[l] * rail_s[ul];
        lz[ul] = p.rail_y[l] * rail_s[ul] + p.rail_z[l] * rail_c[ul];
        const double angle = p.angle[l] + side * kin.rail_roll[s][l];
        const double sg = std::sin(angle), cg = std::cos(angle);
        f.t1.x[l] = 1;
        f.n.y[l] = -side * sg;
        f.n.z[l] = cg;
        f.t2.y[l] = cg;
        f.t2.z[l] = side * sg;
        r.x[l] = p.longitudinal[l];
        r.y[l] = side * (track_.rail_origin(s) + ly[ul]) + kin.rail_dy[s][l] - kin.ry[l];
        r.z[l] = lz[ul] + kin.rail_dz[s][l] - kin.rz[l];
        m.relative_angular_velocity.x[l] = kin.omega.x[l];
        m.relative_angular_velocity.y[l] = kin.omega.y[l];
        m.relative_angular_velocity.z[l] = kin.omega.z[l];
        m.rolling_speed[l] = rolling_speed[l];
      }
      // The wheel point's rigid-body velocity minus the rail's own (irregularity, or the rail
      // mass's translation and roll about its profile origin).
      rigid_point_velocity<W>(kin.vel, kin.omega, r, m.relative_velocity);
      for (int l = 0; l < W; ++l) {
        const auto ul = static_cast<std::size_t>(l);
        m.relative_velocity.y[l] -= kin.rail_vy[s][l] - kin.rail_vroll[s][l] * lz[ul];
        m.relative_velocity.z[l] -= kin.rail_vz[s][l] + kin.rail_vroll[s][l] * side * ly[ul];
      }
      // Flexible wheel: the face nodes around the contact point and its flexible velocity.
      kernels::ContactStencil<W> stencil;
      if (flex != nullptr) {
        double yc[W], rc[W], vcyl[3 * W];
        for (int l = 0; l < W; ++l) {
          yc[l] = side * (track_.wheel_origin_offset() + p.wheel_y[l]);
          rc[l] = p.rolling_radius[l];
        }
        kernels::contact_stencil<W>(flex->surface[s], flex->rule, fstate->mesh_angle[s].v.data(),
                                    yc, rc, stencil);
        kernels::stencil_motion<W>(flex->surface[s], stencil, fstate->wd, vcyl);
        for (int l = 0; l < W; ++l) {
          const auto ul = static_cast<std::size_t>(l);
          const Eigen::Vector3d v = kin.a[ul] * (vcyl[l] * sf[ul].et + vcyl[W + l] * sf[ul].ey +
                                                 vcyl[2 * W + l] * sf[ul].er);
          m.extra_velocity.x[l] = v.x();
          m.extra_velocity.y[l] = v.y();
          m.extra_velocity.z[l] = v.z();
        }
      }
      CreepageLanes<W> cr;
      creepages<W>(m, f, kMinRollingSpeed, cr);
      CreepInput<W> ci;
      ci.a = h.a;
      ci.b = h.b;
      ci.normal_force = h.normal_force;
      for (int l = 0; l < W; ++l) ci.friction[l] = friction_;
      ci.creepage = cr;
      ci.rolling_speed = rolling_speed;
      CreepForces<W> cf;
      creep_forces<W>(creep_, ci, cf);
      double fcyl[3 * W];
      for (int l = 0; l < W; ++l) {
        const bool touching = h.normal_force[l] > 0;
        const double n = touching ? h.normal_force[l] : 0.0;
        const double fx = touching ? cf.fx[l] : 0.0, fy = touching ? cf.fy[l] : 0.0;
        const double mz = touching ? cf.mz[l] : 0.0;
        const double gx = fx, gy = fy * f.t2.y[l] + n * f.n.y[l],
                     gz = fy * f.t2.z[l] + n * f.n.z[l];
        out.penetration[s][k][l] = touching ? p.penetration[l] : 0.0;
        out.normal[s][k][l] = n;
        out.longitudinal[s][k][l] = fx;
        out.lateral[s][k][l] = fy;
        out.spin_moment[s][k][l] = mz;
        out.xi_x[s][k][l] = touching ? cr.longitudinal[l] : 0.0;
        out.xi_y[s][k][l] = touching ? cr.lateral[l] : 0.0;
        out.spin[s][k][l] = touching ? cr.spin[l] : 0.0;
        out.force_x[s][k][l] = gx;
        out.force_y[s][k][l] = gy;
        out.force_z[s][k][l] = gz;
        out.point_y[s][k][l] = r.y[l] + kin.ry[l];
        out.point_z[s][k][l] = r.z[l] + kin.rz[l];
        out.wheel_y[s][k][l] = side * (track_.wheel_origin_offset() + p.wheel_y[l]);
        out.wheel_radius[s][k][l] = p.rolling_radius[l];
        out.q[s][l] += gz;
        out.y[s][l] += gy;
        // The rail takes −(gx, gy, gz) at (side ly, lz) from its profile origin (n_x = 0: the
        // spin moment has no X part).
        out.rail_moment[s][l] -=
            side * ly[static_cast<std::size_t>(l)] * gz - lz[static_cast<std::size_t>(l)] * gy;
        force.x[l] += gx;
        force.y[l] += gy;
        force.z[l] += gz;
        // r × F plus the spin moment about the normal.
        torque.x[l] += r.y[l] * gz - r.z[l] * gy + mz * f.n.x[l];
        torque.y[l] += r.z[l] * gx - r.x[l] * gz + mz * f.n.y[l];
        torque.z[l] += r.x[l] * gy - r.y[l] * gx + mz * f.n.z[l];
        if (flex != nullptr) {
          // The force on the wheel in the contact section's cylindrical components.
          const auto ul = static_cast<std::size_t>(l);
          const Eigen::Vector3d fb = kin.a[ul].transpose() * Eigen::Vector3d(gx, gy, gz);
          fcyl[l] = fb.dot(sf[ul].et);
          fcyl[W + l] = fb.dot(sf[ul].ey);
          fcyl[2 * W + l] = fb.dot(sf[ul].er);
        }
      }
      if (flex != nullptr) {
        kernels::stencil_generalized_force<W>(flex->surface[s], stencil, fcyl, loads.modal.data());
        out.stencil[s][k] = stencil;
        for (int l = 0; l < W; ++l) {
          out.force_t[s][k][l] = fcyl[l];
          out.force_ly[s][k][l] = fcyl[W + l];
          out.force_r[s][k][l] = fcyl[2 * W + l];
        }
      }
    }
  }
  for (int l = 0; l < W; ++l) {
    const Eigen::Matrix3d& al = kin.a[static_cast<std::size_t>(l)];
    const Eigen::Vector3d fb = al.transpose() * Eigen::Vector3d(force.x[l], force.y[l], force.z[l]);
    const Eigen::Vector3d tb =
        al.transpose() * Eigen::Vector3d(torque.x[l], torque.y[l], torque.z[l]);
    for (int i = 0; i < 3; ++i) {
      loads.force[i * W + l] += fb(i);
      loads.torque[i * W + l] += tb(i);
    }
  }
}

#define FLEXRAIL_COUPLING_INSTANCES(W)                                                       \
  template void RigidWheelRailContact::evaluate<W>(const double*, int, WheelRailForces<W>&,  \
                                                   body::BodyLoads<W>&) const;               \
  template void RigidWheelRailContact::evaluate<W>(                                          \
      const ContactKinematics<W>&, const FlexibleWheels*, const FlexibleWheelState<W>*,      \
      WheelRailForces<W>&, body::BodyLoads<W>&) const;                                       \
  template void add_force_at_body_point<W>(body::BodyLoads<W>&, int, const Eigen::Matrix3d&, \
                                           const Eigen::Vector3d&, const Eigen::Vector3d&);
FLEXRAIL_COUPLING_INSTANCES(1)
FLEXRAIL_COUPLING_INSTANCES(kDefaultLanes)
#undef FLEXRAIL_COUPLING_INSTANCES

}  // namespace flexrail::vehicle
