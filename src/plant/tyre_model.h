// The project's own tyre model: what turns a wheel's slip into the tangential road force, for the
// MuJoCo plant (per wheel, on MuJoCo's contact normal load) and, linearised, for the bicycle plant.
//
// Why a tyre model of our own: MuJoCo's contact friction is a soft velocity constraint whose
// effective cornering stiffness grows with speed (shared/vehicle/TYRES.md), which makes a
// near-kinematic car. Here the wheel contacts are frictionless in the tangent plane (condim 1) and
// these forces are applied at the contact point instead.
//
// Model (choices where the literature leaves room):
//  * Stiffnesses. Cornering stiffness per tyre Ky(Fz) = ky1 * Fz0 * sin(2 atan(Fz / (ky2 * Fz0))),
//    the load dependency of Pacejka's Magic Formula 5.2 (Pacejka, Tire and Vehicle Dynamics, 3rd ed.
//    2012, eq. 4.E25, no camber): degressive with load, which is what gives a car its load-transfer
//    understeer. Longitudinal slip stiffness Kx(Fz) = kx1 * Fz (eq. 4.E15 with the load terms off).
//  * Combined slip, saturation. The stiffness-weighted slips ux = Kx*sx, uy = Ky*sy are the forces a
//    linear tyre would give; their vector sum u goes through one Magic Formula shape
//    F = mu*Fz * sin(C atan(B x - E (B x - atan(B x)))), x = u / (mu Fz), B = 1/C (so dF/du = 1 at the
//    origin: the linear range is exactly Kx, Ky), and F is shared out along (ux, uy). This is the
//    similarity method for combined slip on a friction circle (Pacejka 2012, section 4.3.2): one
//    shape for both directions, an isotropic grip limit mu*Fz, a force peak, then a sliding level of
//    sin(C*pi/2) mu Fz.
//  * Transient slip and low speed. The slips are states with relaxation lengths (the single contact
//    point transient model, Pacejka 2012 section 7.2.1):
//        sigma_x dsx/dt + |Vx| sx = -Vsx,   sigma_y dsy/dt + |Vx| sy = -Vsy,
//    where Vx is the wheel centre's speed along the wheel heading and Vsx, Vsy the slip velocity of the
//    tyre material at the contact. In steady state sx is the slip ratio and sy = tan(slip angle) with
//    Fy's sign; at standstill the states become tyre deflections over the relaxation length, so a
//    stopped car is held by a tyre spring instead of a division by zero. They are integrated
//    implicitly (unconditionally stable for any speed and time step). Below `low_speed_mps` a
//    damping on the slip velocity is blended in (Pacejka 2012 section 8.6, low-speed damping) so that
//    the tyre spring does not oscillate undamped at standstill.
//  * Aligning moment: Mz = -t * Fy with a pneumatic trail t = t0 (1 - x/x_peak), clipped at 0 once
//    the tyre slides (Pacejka 2012 section 4.3.2, the trail falls with slip).
//
// Parameters and their sources are in models/README.md ("Tyres"); defaults below.
#pragma once

#include <string>

namespace autopath::plant {

struct TyreParams {
  double mu = 1.0;                     // peak friction coefficient, dry asphalt
  double nominal_load_n = 4500.0;      // Fz0
  double ky1 = 20.0;                   // peak of Ky / Fz0 [1/rad]
  double ky2 = 2.0;                    // load of peak Ky, in Fz0
  double kx1 = 18.0;                   // Kx / Fz [-]
  double shape_c = 1.4;                // Magic Formula shape factor C (1 < C < 2)
  double curvature_e = 0.0;            // Magic Formula curvature factor E (E <= 1)
  double relaxation_length_x_m = 0.2;  // sigma_x
  double relaxation_length_y_m = 0.45; // sigma_y
  double low_speed_mps = 2.0;          // below this the low-speed damping fades in linearly
  double low_speed_damping_x_nspm = 3000.0;  // at Fz0, scales with Fz
  double low_speed_damping_y_nspm = 8000.0;  // at Fz0, scales with Fz
  double pneumatic_trail_m = 0.035;    // t0 at small slip

  // Ceres-style validation: false and a message naming the field and the rule it broke.
  bool IsValid(std::string* error) const;
};

// The transient slip states of one tyre (or one axle of the bicycle model).
struct TyreSlipState {
  double sx = 0.0;                     // longitudinal slip (positive drives)
  double sy = 0.0;                     // lateral slip, tan(slip angle) with Fy's sign
};

// Kinematics of one wheel over the ground plane, in the wheel's heading frame (x along the heading,
// y to its left, both in the ground plane).
struct TyreKinematics {
  double load_n = 0.0;                 // normal load Fz (<= 0: the wheel is off the ground)
  double vx_mps = 0.0;                 // wheel centre velocity along the heading
  double slip_vx_mps = 0.0;            // velocity of the tyre material at the contact, along x
  double slip_vy_mps = 0.0;            // ... along y
};

struct TyreForce {
  double fx_n = 0.0;                   // along the wheel heading
  double fy_n = 0.0;                   // to the left of the heading
  double mz_nm = 0.0;                  // aligning moment about the contact normal
};

class TyreModel {
 public:
  // Throws autopath::InputError (key "tyre.<field>") if `params` is invalid.
  explicit TyreModel(const TyreParams& params);

  const TyreParams& params() const { return params_; }

  // Cornering stiffness Ky(Fz) [N/rad] and longitudinal slip stiffness Kx(Fz) [N] of one tyre.
  double CorneringStiffness(double load_n) const;
  double SlipStiffness(double load_n) const;

  // Advances `state` by dt_s for the kinematics `k` and returns the force of the new state.
  TyreForce Step(const TyreKinematics& k, double dt_s, TyreSlipState* state) const;

  // Steady-state force for a slip ratio and a slip angle (no transient, no low-speed damping):
  // for tests and for the documentation's curves.
  TyreForce SteadyState(double load_n, double slip_ratio, double slip_angle_rad) const;

  // Advances only the transient lateral slip of a linear axle (the bicycle model: the same
  // relaxation equation, no saturation) and returns the new sy. `lateral_slip_vy_mps` is the axle's
  // lateral velocity in its wheel frame, `vx_mps` along it.
  double StepLateralSlip(double vx_mps, double lateral_slip_vy_mps, double dt_s, double sy) const;
  // Low-speed damping weight in [0, 1] at speed |vx_mps|.
  double LowSpeedWeight(double vx_mps) const;

 private:
  // Combined-slip force from stiffness-weighted slips (linear forces) ux, uy at load fz.
  TyreForce Combine(double fz, double ux, double uy) const;

  TyreParams params_;
  double x_peak_ = 0.0;                // normalised slip of the force peak
};

}  // namespace autopath::plant
