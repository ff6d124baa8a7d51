// Narrow phase of the contact model (issue 39): MuJoCo 2.2.2's sphere-sphere,
// sphere-capsule and capsule-capsule tests (engine_collision_primitive.c) and
// its contact frame (mju_makeFrame), after forward_kinematics. The broad phase
// tests the bodies' bounding spheres, then MuJoCo's geom bounding-sphere filter.
#pragma once
#include <vector>

#include "core/contact_geometry.hpp"
#include "core/data.hpp"
#include "core/model.hpp"

namespace whip {

struct Contact {
  int geom1 = -1, geom2 = -1;  // the normal points from geom1 to geom2
  int body1 = -1, body2 = -1;
  double dist = 0.0;           // < 0: penetration
  Vec3 pos = Vec3::Zero();     // world, midway between the surfaces
  Mat3 frame = Mat3::Identity();  // rows: normal, first tangent, second tangent
};

// Contacts with dist < margin (0) into `out` (cleared; its capacity is kept:
// no allocation while out.size() stays below the capacity reserved). Returns
// false when more than settings.max_contacts were found (the rest dropped).
bool detect_contacts(const ContactModel& contacts, const Data& data, std::vector<Contact>& out);

// The primitives themselves, in world coordinates (exposed for the tests):
// each appends 0, 1 (or, parallel capsules, up to 2) contacts with dist <= margin.
int sphere_sphere(const Vec3& p1, double r1, const Vec3& p2, double r2, const Vec3& z1, const Vec3& z2, Contact* out);
int sphere_capsule(const Vec3& p1, double r1, const Vec3& p2, const Vec3& axis2, double half2, double r2,
                   const Vec3& z1, Contact* out);
int capsule_capsule(const Vec3& p1, const Vec3& axis1, double half1, double r1, const Vec3& p2, const Vec3& axis2,
                    double half2, double r2, Contact* out);
// mju_makeFrame: the normal's frame, tangent 1 from (0, 1, 0) (else (0, 0, 1)).
Mat3 contact_frame(const Vec3& normal);

}  // namespace whip
