#pragma once
// The one-mass model's parameters ([one_mass]): plain data; its response is
// analysis/one_mass_model.hpp.

namespace rotor {

// The symmetric one-mass (Jeffcott) model of thesis appendix C (after Rieger, thesis ref. [31];
// Fig. C1, Fig. 16b): a mass M with eccentricity a at midspan, joined to each of two identical
// bearings by a massless shaft half of stiffness Ks; each bearing is a spring K and a dashpot D to
// ground, isotropic (so every orbit is a forward circle).
struct OneMassModel {
  double mass = 0.0;               // M = W / g [kg]
  double eccentricity = 0.0;       // a [m] (unbalance U = M a)
  double shaft_stiffness = 0.0;    // Ks, mass to one bearing [N/m] (midspan stiffness 2 Ks)
  double bearing_stiffness = 0.0;  // K [N/m], each bearing
  // D [N s/m], each bearing; with damping_times_speed the product Omega D [N/m] held constant.
  double bearing_damping = 0.0;
  bool damping_times_speed = false;
};

}  // namespace rotor
