# Drive-by-wire values of the 2022 Chevrolet Bolt EUV for the PACMod3 adapter (src/dbw) and the emulated
# car. Read by src/config/dbw_vehicle_loader.h, which lists the schema; every key is required.
# The Bolt is not in the PACMod3 sheet's vehicle list: we assume the newer (Lexus-style) status path.
# The pedal curves are a first calibration, to be replaced by a measured one from the car (level road,
# ~10 m/s); the adapter's speed feedback corrects what they miss.
name: bolt_euv_2022
steering:
  ratio: 16.8                       # steering-wheel angle / road-wheel angle (shared/vehicle)
  sign: 1                           # POSITION > 0 turns left ([GAP] in the sheet: verify on the car)
  max_road_wheel_rad: 0.52          # paper Table II
  max_road_wheel_rate_radps: 0.6
longitudinal:
  max_accel_mps2: 3.0               # paper Table II
  max_decel_mps2: 3.0
  max_accel_pedal: 0.8
  max_brake_pedal: 0.8
  accel_pedal:
    pedal:      [0.0, 0.2, 0.5, 1.0]
    accel_mps2: [-0.3, 0.6, 2.0, 3.8]   # pedal 0 coasts with drag and regeneration
  brake_pedal:
    pedal:      [0.0, 0.3, 0.6, 1.0]
    decel_mps2: [0.0, 1.5, 4.0, 8.0]
  speed_feedback:
    kp_per_s: 0.8
    ki_per_s2: 0.2
    max_correction_mps2: 1.0
  standstill:
    speed_mps: 0.05
    brake_pedal: 0.3
protocol:
  status_path: global_rpt_2
  reports: [ACCEL_RPT, BRAKE_RPT, STEERING_RPT, VEHICLE_SPEED_RPT, WHEEL_SPEED_RPT, GLOBAL_RPT_2,
            COMPONENT_RPT_00, WATCHDOG_RPT_2, ESTOP_RPT]
  sanity_check_required: true
  command_period_s: 0.033333333
  min_frame_gap_s: 0.0005
  timeout_periods: 3
  enable_timeout_s: 1.0
