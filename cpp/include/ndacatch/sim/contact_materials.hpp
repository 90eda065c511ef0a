// What the ball meets on the hand: restitution and Coulomb friction of the
// ball against each kind of surface, as pair values (the ball's rubber on the
// fingertip pad, on the bare links and palm), which is how contact data are
// measured. Bullet would multiply per-body coefficients; a collider given a
// ContactMaterial overrides that product with the pair's value instead.
#pragma once

#include <string>

class btCollisionObject;

namespace ndacatch {

struct ContactMaterial {
  double restitution = 0.0;  // of the normal velocity, in [0, 1]
  double friction = 0.81;    // Coulomb coefficient of the pair
  // The ball's rolling and spinning friction on this surface (BallParams),
  // three more solver rows per contact point; false: none (a physics change
  // that makes a held ball's tick cheaper; docs/benchmarks.md shows what it
  // changes).
  bool rolling_friction = true;
};

// The hand's surfaces: the distal links carrying the fingertip pads, and every
// other link (phalanges and palm). The defaults are the ideal world's: no
// bounce, rubber on rubber (0.9 x 0.9).
struct ContactParams {
  ContactMaterial fingertip;
  ContactMaterial link;
};

// Contacts of `object` with the ball take `material`'s restitution and
// friction (the pointer must outlive the object).
void use_contact_material(btCollisionObject& object, const ContactMaterial* material);

// Throws std::invalid_argument naming the first bad value (key_prefix + "contact.fingertip_restitution", ...).
void validate(const ContactParams& contact, const std::string& key_prefix = "");

}  // namespace ndacatch
