#include "ndacatch/sim/contact_materials.hpp"

#include <btBulletDynamicsCommon.h>

#include "ndacatch/util/check.hpp"

namespace ndacatch {
namespace {

const ContactMaterial* material_of(const btCollisionObjectWrapper* w) {
  const btCollisionObject* o = w->getCollisionObject();
  if (!(o->getCollisionFlags() & btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK)) return nullptr;
  return static_cast<const ContactMaterial*>(o->getUserPointer());
}

// Bullet's position correction pushes a penetrating ball out at
// erp * depth / dt, energy an impact does not have: at its default 0.2 a 1 mm
// penetration adds 0.2 m/s to every rebound (measured: 2 m/s onto the palm at
// e = 0.5 came back at 0.6 of its speed). At 0.02 that is 0.02 m/s, and a
// held ball's penetration still recovers (time constant dt / erp = 50 ms).
constexpr double kHandContactErp = 0.02;

// Bullet calls this for every contact point it adds or refreshes on an
// object flagged CF_CUSTOM_MATERIAL_CALLBACK, after computing the product.
bool pair_material(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int, const btCollisionObjectWrapper* b,
                   int, int) {
  const ContactMaterial* m = material_of(a);
  if (!m) m = material_of(b);
  if (m) {
    cp.m_combinedRestitution = m->restitution;
    cp.m_combinedFriction = m->friction;
    cp.m_contactERP = kHandContactErp;
    cp.m_contactPointFlags |= BT_CONTACT_FLAG_HAS_CONTACT_ERP;
    if (!m->rolling_friction) cp.m_combinedRollingFriction = cp.m_combinedSpinningFriction = 0;  // no rows
  }
  return true;
}

}  // namespace

void use_contact_material(btCollisionObject& object, const ContactMaterial* material) {
  // One function for every world in the process: it reads each object's own material.
  gContactAddedCallback = pair_material;
  object.setUserPointer(const_cast<ContactMaterial*>(material));
  object.setCollisionFlags(object.getCollisionFlags() | btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
}

void validate(const ContactParams& c, const std::string& key_prefix) {
  const auto key = [&](const char* k) { return key_prefix + "contact." + k; };
  check::in_closed(c.fingertip.restitution, 0.0, 1.0, key("fingertip_restitution"));
  check::in_closed(c.link.restitution, 0.0, 1.0, key("link_restitution"));
  // Bullet clamps combined friction to 10; beyond 2 no pair of solids is measured.
  check::in_closed(c.fingertip.friction, 0.0, 2.0, key("fingertip_friction"));
  check::in_closed(c.link.friction, 0.0, 2.0, key("link_friction"));
}

}  // namespace ndacatch
