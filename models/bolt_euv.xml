<!-- 2022 Chevrolet Bolt EUV, built from shared/vehicle/bolt_euv_2022.md; every figure is checked
     against autopath::VehicleParams / plant::VehicleModelConfig by tests/plant/mujoco_model_test.cc.
     Frames: the chassis body's origin is the rear-axle centre at wheel-centre height, x forward,
     y left, z up. Lengths in m, masses in kg, angles in rad.

     Mass budget (total 1669 kg, centre of mass 0.4 L = 1.070 m behind the front axle, 0.55 m high):
       4 x (knuckle 20 kg + wheel 20 kg) unsprung at wheel-centre height, so the chassis carries
       1509 kg at 1.6334 m ahead of the rear axle and 0.5740 m above ground. Yaw inertia 2500 kg m^2
       about the car's centre of mass: chassis 2106.5 + unsprung parallel axis 388.9 + own 3.4 + 1.2.
     Suspension: one slide joint per corner, preloaded by springref so the static position is q = 0:
       front 35 kN/m (1.4 Hz on ~461 kg), 2.8 kN s/m; rear 26 kN/m (1.5 Hz on ~294 kg), 1.9 kN s/m.
     Steering: one hinge per front wheel (kingpin through the wheel centre, zero scrub radius), each
       held by a position servo whose stiffness is the steering system's compliance (7.5 kN m/rad);
       the plant sets the two Ackermann angles from its rate-limited servo.
     Drive: a motor actuator per front wheel (the plant splits the axle torque evenly: open
       differential); the motor rotor (0.03 kg m^2 x 7.05^2) is the front spin joints' armature.
     Brakes: the plant sets each spin joint's frictionloss to its brake torque (an exact Coulomb
       brake that also holds the car at standstill).
     Tyres: a sphere of the tyre radius per wheel touching only the floor, frictionless (condim 1):
       the tangential forces come from plant::TyreModel (models/README.md). -->
<mujoco model="bolt_euv">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="Euler" cone="elliptic"/>
  <size njmax="600" nconmax="150"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
  </visual>

  <asset>
    <material name="bolt_paint" rgba="0.75 0.08 0.08 1" specular="0.6" shininess="0.6" reflectance="0.1"/>
    <material name="bolt_glass" rgba="0.08 0.1 0.14 1" specular="0.9" shininess="0.9"/>
    <material name="bolt_trim" rgba="0.05 0.05 0.05 1"/>
    <material name="bolt_tyre" rgba="0.06 0.06 0.06 1"/>
    <material name="bolt_rim" rgba="0.7 0.7 0.72 1" specular="0.8"/>
    <material name="bolt_head_lamp" rgba="1 1 0.85 1" emission="0.6"/>
    <material name="bolt_tail_lamp" rgba="0.9 0.05 0.05 1" emission="0.4"/>
  </asset>

  <default>
    <default class="bolt">
      <joint armature="0" damping="0" frictionloss="0"/>
      <geom contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001"/>
      <default class="bolt_visual">
        <geom contype="0" conaffinity="0" group="1" mass="0"/>
      </default>
      <!-- Tyre contact: contype 2 meets only the floor (conaffinity 3), never obstacles or the body;
           priority 1 so its condim 1 (frictionless) wins over the floor's condim 3.
           Settings from shared/vehicle/TYRES.md: sphere, solref 0.02 1, solimp 0 0.95 0.001. -->
      <default class="bolt_tyre_contact">
        <geom type="sphere" size="0.3235" contype="2" conaffinity="0" condim="1" priority="1" group="3"
              solref="0.02 1" solimp="0 0.95 0.001" mass="0"/>
      </default>
      <default class="bolt_front_suspension">
        <joint type="slide" axis="0 0 1" range="-0.08 0.08" stiffness="35000" springref="-0.129128" damping="2800"/>
      </default>
      <default class="bolt_rear_suspension">
        <joint type="slide" axis="0 0 1" range="-0.08 0.08" stiffness="26000" springref="-0.110853" damping="1900"/>
      </default>
      <default class="bolt_steer">
        <joint type="hinge" axis="0 0 1" range="-0.75 0.75" damping="110"/>
      </default>
      <default class="bolt_front_spin">
        <joint type="hinge" axis="0 1 0" armature="0.7455375"/>
      </default>
      <default class="bolt_rear_spin">
        <joint type="hinge" axis="0 1 0"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="chassis" pos="0 0 0.3235" childclass="bolt">
      <freejoint name="chassis_free"/>
      <inertial pos="1.633363 0 0.250516" mass="1509" diaginertia="550 2150 2106.508"/>
      <!-- Collision body: the 4.306 x 1.770 footprint (0.771 m rear overhang, 0.86 m front),
           from 0.17 m ground clearance; the cabin above it. -->
      <geom name="body_lower" type="box" pos="1.382 0 0.2365" size="2.153 0.885 0.39" material="bolt_paint"/>
      <geom name="body_cabin" type="box" pos="1.2 0 0.965" size="1.3 0.76 0.3275" material="bolt_paint"/>
      <!-- Glass: windscreen and rear window raked, side windows and a black roof band. -->
      <geom class="bolt_visual" type="box" pos="2.52 0 0.93" size="0.02 0.72 0.3" euler="0 -0.75 0" material="bolt_glass"/>
      <geom class="bolt_visual" type="box" pos="-0.12 0 0.98" size="0.02 0.7 0.24" euler="0 0.35 0" material="bolt_glass"/>
      <geom class="bolt_visual" type="box" pos="1.2 0.762 1.02" size="1.15 0.005 0.2" material="bolt_glass"/>
      <geom class="bolt_visual" type="box" pos="1.2 -0.762 1.02" size="1.15 0.005 0.2" material="bolt_glass"/>
      <geom class="bolt_visual" type="box" pos="1.2 0 1.293" size="1.1 0.6 0.005" material="bolt_glass"/>
      <geom class="bolt_visual" type="box" pos="3.2 0 0.628" size="0.33 0.8 0.01" euler="0 0.12 0" material="bolt_paint"/>
      <geom class="bolt_visual" type="box" pos="3.54 0 0.3" size="0.012 0.5 0.06" material="bolt_trim"/>
      <geom class="bolt_visual" type="box" pos="3.53 0.62 0.45" size="0.01 0.17 0.05" material="bolt_head_lamp"/>
      <geom class="bolt_visual" type="box" pos="3.53 -0.62 0.45" size="0.01 0.17 0.05" material="bolt_head_lamp"/>
      <geom class="bolt_visual" type="box" pos="-0.775 0.66 0.5" size="0.01 0.14 0.06" material="bolt_tail_lamp"/>
      <geom class="bolt_visual" type="box" pos="-0.775 -0.66 0.5" size="0.01 0.14 0.06" material="bolt_tail_lamp"/>
      <geom class="bolt_visual" type="box" pos="1.382 0 -0.13" size="2.16 0.89 0.03" material="bolt_trim"/>

      <body name="knuckle_fl" pos="2.675 0.755 0">
        <inertial pos="0 0 0" mass="20" diaginertia="0.3 0.3 0.3"/>
        <joint name="susp_fl" class="bolt_front_suspension"/>
        <joint name="steer_fl" class="bolt_steer"/>
        <body name="wheel_fl">
          <inertial pos="0 0 0" mass="20" diaginertia="0.55 0.9 0.55"/>
          <joint name="spin_fl" class="bolt_front_spin"/>
          <geom name="tyre_fl" class="bolt_tyre_contact"/>
          <geom class="bolt_visual" type="cylinder" zaxis="0 1 0" size="0.3235 0.1075" material="bolt_tyre"/>
          <geom class="bolt_visual" type="cylinder" zaxis="0 1 0" size="0.215 0.11" material="bolt_rim"/>
          <geom class="bolt_visual" type="box" size="0.2 0.112 0.03" material="bolt_trim"/>
        </body>
      </body>
      <body name="knuckle_fr" pos="2.675 -0.755 0">
        <inertial pos="0 0 0" mass="20" diaginertia="0.3 0.3 0.3"/>
        <joint name="susp_fr" class="bolt_front_suspension"/>
        <joint name="steer_fr" class="bolt_steer"/>
        <body name="wheel_fr">
          <inertial pos="0 0 0" mass="20" diaginertia="0.55 0.9 0.55"/>
          <joint name="spin_fr" class="bolt_front_spin"/>
          <geom name="tyre_fr" class="bolt_tyre_contact"/>
          <geom class="bolt_visual" type="cylinder" zaxis="0 1 0" size="0.3235 0.1075" material="bolt_tyre"/>
          <geom class="bolt_visual" type="cylinder" zaxis="0 1 0" size="0.215 0.11" material="bolt_rim"/>
          <geom class="bolt_visual" type="box" size="0.2 0.112 0.03" material="bolt_trim"/>
        </body>
      </body>
      <body name="knuckle_rl" pos="0 0.755 0">
        <inertial pos="0 0 0" mass="20" diaginertia="0.3 0.3 0.3"/>
        <joint name="susp_rl" class="bolt_rear_suspension"/>
        <body name="wheel_rl">
          <inertial pos="0 0 0" mass="20" diaginertia="0.55 0.9 0.55"/>
          <joint name="spin_rl" class="bolt_rear_spin"/>
          <geom name="tyre_rl" class="bolt_tyre_contact"/>
          <geom class="bolt_visual" type="cylinder" zaxis="0 1 0" size="0.3235 0.1075" material="bolt_tyre"/>
          <geom class="bolt_visual" type="cylinder" zaxis="0 1 0" size="0.215 0.11" material="bolt_rim"/>
          <geom class="bolt_visual" type="box" size="0.2 0.112 0.03" material="bolt_trim"/>
        </body>
      </body>
      <body name="knuckle_rr" pos="0 -0.755 0">
        <inertial pos="0 0 0" mass="20" diaginertia="0.3 0.3 0.3"/>
        <joint name="susp_rr" class="bolt_rear_suspension"/>
        <body name="wheel_rr">
          <inertial pos="0 0 0" mass="20" diaginertia="0.55 0.9 0.55"/>
          <joint name="spin_rr" class="bolt_rear_spin"/>
          <geom name="tyre_rr" class="bolt_tyre_contact"/>
          <geom class="bolt_visual" type="cylinder" zaxis="0 1 0" size="0.3235 0.1075" material="bolt_tyre"/>
          <geom class="bolt_visual" type="cylinder" zaxis="0 1 0" size="0.215 0.11" material="bolt_rim"/>
          <geom class="bolt_visual" type="box" size="0.2 0.112 0.03" material="bolt_trim"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- Drive torque per front wheel [N m]: half of the motor's 360 x 7.05 = 2538 N m at the axle. -->
    <motor name="drive_fl" joint="spin_fl" gear="1" ctrlrange="-1269 1269"/>
    <motor name="drive_fr" joint="spin_fr" gear="1" ctrlrange="-1269 1269"/>
    <position name="steer_fl" joint="steer_fl" kp="7500" ctrlrange="-0.75 0.75"/>
    <position name="steer_fr" joint="steer_fr" kp="7500" ctrlrange="-0.75 0.75"/>
  </actuator>
</mujoco>
