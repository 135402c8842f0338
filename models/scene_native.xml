<mujoco model="soft_snake_native scene">
  <include file="soft_snake_native.xml" />
  <visual>
    <global offwidth="1280" offheight="720" />
  </visual>
  <asset>
    <material name="water" rgba="0.2 0.45 0.8 0.35" />
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 3" dir="0 0 -1" directional="true" />
    <geom name="water_surface" type="plane" size="5 5 0.1" pos="0 0 0" material="water" group="3" contype="0" conaffinity="0" />
    <camera name="side" pos="0.22 -1.2 0.45" xyaxes="1 0 0 0 0.35 1" />
    <camera name="top" pos="0.22 0 1.3" xyaxes="1 0 0 0 1 0" />
  </worldbody>
</mujoco>
