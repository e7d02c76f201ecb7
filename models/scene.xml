<!-- The scene plant::MujocoPlant loads (src/plant/mujoco_plant.h), as a template: the plant fills in
     each name in double braces and loads the result from memory (an mjVFS), never from a file.
       car_file, items_file  the two model files (absolute paths; MujocoPlantConfig::car_file, items_file)
       obstacle_assets       a mesh per convex piece of each polygon item
       floor_size            the floor plane's half sizes and grid spacing (floor_half_size_m)
       obstacle_bodies       one static body per obstacle of the scenario, its geoms sized from it, and one
                             kinematic (mocap) body per moving item, moved by the plant every step
       traffic_light_bodies  per traffic light a static body (pole, housing, dark lamps) and three mocap
                             bodies, its lit lamps (the plant shows the current phase's)
     The floor meets the body (contype bit 1) and the tyres (bit 2); obstacles meet only the body. -->
<mujoco model="autopath_scene">
  <include file="{{car_file}}"/>
  <include file="{{items_file}}"/>
  <asset>
    <texture name="scene_sky" type="skybox" builtin="gradient" rgb1="0.6 0.75 0.95" rgb2="0.15 0.2 0.3" width="256" height="256"/>
    <texture name="scene_ground" type="2d" builtin="checker" rgb1="0.33 0.34 0.35" rgb2="0.3 0.31 0.32" width="256" height="256"/>
    <material name="scene_ground" texture="scene_ground" texrepeat="1 1" texuniform="true" reflectance="0.05"/>
{{obstacle_assets}}  </asset>
  <worldbody>
    <light name="sun" directional="true" pos="0 0 50" dir="-0.3 -0.2 -1" diffuse="0.8 0.8 0.8" specular="0.2 0.2 0.2" castshadow="true"/>
    <geom name="floor" type="plane" size="{{floor_size}}" contype="1" conaffinity="3" condim="3" friction="1 0.005 0.0001" material="scene_ground"/>
{{obstacle_bodies}}{{traffic_light_bodies}}  </worldbody>
</mujoco>
