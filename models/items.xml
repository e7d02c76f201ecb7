<!-- Roadway items that scenarios place, as default classes: MujocoPlant writes one static body per
     autopath::Obstacle at its pose and gives each geom its size from the obstacle (radius/height for
     the cylinders, length/width/height for the boxes, a mesh asset per convex piece for a polygon). The collision geom of each item is exactly the
     obstacle's footprint shape (class *_collision); the others are looks only. Sizes in the
     comments are the typical ones a scenario would use. -->
<mujoco model="autopath_items">
  <asset>
    <material name="item_orange" rgba="1 0.42 0.02 1" specular="0.3"/>
    <material name="item_white" rgba="0.95 0.95 0.95 1" specular="0.5" emission="0.1"/>
    <material name="item_black" rgba="0.08 0.08 0.08 1"/>
    <material name="item_grey" rgba="0.55 0.56 0.58 1"/>
    <material name="item_sign" rgba="0.8 0.05 0.05 1" emission="0.1"/>
    <material name="item_car_paint" rgba="0.15 0.3 0.6 1" specular="0.6" reflectance="0.1"/>
    <material name="item_car_glass" rgba="0.08 0.1 0.14 1" specular="0.9"/>
    <material name="item_concrete" rgba="0.68 0.66 0.62 1" specular="0.1"/>
    <material name="item_moving" rgba="0.85 0.75 0.1 1" specular="0.3"/>
    <material name="light_red" rgba="1 0.08 0.05 1" emission="1"/>
    <material name="light_yellow" rgba="1 0.75 0.05 1" emission="1"/>
    <material name="light_green" rgba="0.1 1 0.3 1" emission="1"/>
  </asset>
  <default>
    <default class="item">
      <geom contype="1" conaffinity="1" condim="3" friction="0.8 0.005 0.0001"/>
      <default class="item_visual">
        <geom contype="0" conaffinity="0" group="1"/>
      </default>
      <!-- Traffic barrel (drum), about r 0.3, h 1.0: orange with white reflective bands. -->
      <default class="barrel_collision"><geom type="cylinder" material="item_orange"/></default>
      <default class="barrel_band"><geom type="cylinder" material="item_white" contype="0" conaffinity="0" group="1"/></default>
      <!-- Traffic cone, about r 0.18 (base), h 0.7: the collision cylinder is the base footprint; the
           looks are a black base plate and a stack of narrowing orange and white rings. -->
      <default class="cone_collision"><geom type="cylinder" material="item_orange" group="3"/></default>
      <default class="cone_base"><geom type="box" material="item_black" contype="0" conaffinity="0" group="1"/></default>
      <default class="cone_ring"><geom type="cylinder" material="item_orange" contype="0" conaffinity="0" group="1"/></default>
      <default class="cone_band"><geom type="cylinder" material="item_white" contype="0" conaffinity="0" group="1"/></default>
      <!-- Barricade (type III), about 2.4 x 0.6 x 1.5: two legs and three striped rails. -->
      <default class="barricade_collision"><geom type="box" material="item_white" group="3"/></default>
      <default class="barricade_leg"><geom type="box" material="item_grey" contype="0" conaffinity="0" group="1"/></default>
      <default class="barricade_rail"><geom type="box" material="item_white" contype="0" conaffinity="0" group="1"/></default>
      <default class="barricade_stripe"><geom type="box" material="item_orange" contype="0" conaffinity="0" group="1"/></default>
      <!-- Sign on a post or a stand, about 0.6 x 0.6 x 2.1: the collision box is the footprint of the
           stand; the plate sits at the top. -->
      <default class="sign_collision"><geom type="box" material="item_grey" group="3"/></default>
      <default class="sign_post"><geom type="cylinder" material="item_grey" contype="0" conaffinity="0" group="1"/></default>
      <default class="sign_plate"><geom type="box" material="item_sign" contype="0" conaffinity="0" group="1"/></default>
      <!-- Parked car, about 4.5 x 1.8 x 1.5: body box (the collision shape), cabin and wheels. -->
      <default class="parked_car_collision"><geom type="box" material="item_car_paint" group="3"/></default>
      <default class="parked_car_body"><geom type="box" material="item_car_paint" contype="0" conaffinity="0" group="1"/></default>
      <default class="parked_car_cabin"><geom type="box" material="item_car_glass" contype="0" conaffinity="0" group="1"/></default>
      <default class="parked_car_wheel"><geom type="cylinder" material="item_black" contype="0" conaffinity="0" group="1" zaxis="0 1 0"/></default>
      <!-- Pillar, post or bollard (CommonRoad's circle obstacles): a plain concrete cylinder. -->
      <default class="pillar_collision"><geom type="cylinder" material="item_concrete"/></default>
      <!-- Polygon item (a wall, a building, a kerbed island: CommonRoad's polygon obstacles): one prism
           mesh per convex piece of its outline, from the ground to its height; the pieces tile the
           outline exactly, so the solid is the polygon's prism (src/common/polygon.h). -->
      <default class="polygon_collision"><geom type="mesh" material="item_concrete"/></default>
      <!-- Moving items (issue 16, item 2): kinematic (mocap) bodies the plant moves every step. A
           pedestrian is an upright cylinder, a cyclist and a car boxes (common/moving_obstacle.h). -->
      <default class="pedestrian_collision"><geom type="cylinder" material="item_moving"/></default>
      <default class="moving_box_collision"><geom type="box" material="item_moving"/></default>
      <!-- Traffic light (issue 16, item 1): a pole, a housing and three dark lamps; the lit lamp of the
           current phase is a mocap body (light_lamp_on) the plant moves onto its dark lamp, the others
           below the floor. Looks only: a light is no obstacle. -->
      <default class="light_pole"><geom type="cylinder" material="item_grey" contype="0" conaffinity="0" group="1"/></default>
      <default class="light_housing"><geom type="box" material="item_black" contype="0" conaffinity="0" group="1"/></default>
      <default class="light_lamp_off"><geom type="sphere" rgba="0.18 0.18 0.18 1" contype="0" conaffinity="0" group="1"/></default>
      <default class="light_lamp_on"><geom type="sphere" contype="0" conaffinity="0" group="1"/></default>
    </default>
  </default>
</mujoco>
