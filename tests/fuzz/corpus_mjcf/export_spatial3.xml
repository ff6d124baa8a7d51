<mujoco model="whip">
  <!-- uniform whip from the command line (6 DOF), exported by whip. Joint angles are relative: at q = 0
       every body frame is aligned with its parent's. Springs rest at 0. Ideal point masses carry the
       rotational inertia placeholder 1e-12 (the compiler rejects less than 1e-15). -->
  <compiler angle="radian" inertiafromgeom="false"/>
  <option timestep="0.0001" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable" energy="enable"/>
  </option>
  <default>
    <joint type="hinge" limited="false" armature="0" frictionloss="0"/>
    <geom contype="0" conaffinity="0" rgba="0.6 0.4 0.2 1"/>
  </default>
  <worldbody>
    <site name="target" pos="0.31000000000000005 0 0" size="0.01" rgba="1 0 0 1"/>
    <body name="node_1" pos="0 0 0">
      <joint name="node_1_x" axis="1 0 0" stiffness="0" damping="0"/>
      <joint name="node_1_y" axis="0 -1 0" stiffness="0" damping="0"/>
      <inertial pos="0 0 -0.1" mass="0.1" diaginertia="5.760000000000002e-06 5.760000000000002e-06 5.760000000000002e-06"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
      <geom type="sphere" pos="0 0 -0.1" size="0.012"/>
      <body name="node_2" pos="0 0 -0.1">
        <joint name="node_2_x" axis="1 0 0" stiffness="0" damping="0"/>
        <joint name="node_2_y" axis="0 -1 0" stiffness="0" damping="0"/>
        <inertial pos="0 0 -0.1" mass="0.1" diaginertia="5.760000000000002e-06 5.760000000000002e-06 5.760000000000002e-06"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
        <geom type="sphere" pos="0 0 -0.1" size="0.012"/>
        <body name="node_3" pos="0 0 -0.1">
          <joint name="node_3_x" axis="1 0 0" stiffness="0" damping="0"/>
          <joint name="node_3_y" axis="0 -1 0" stiffness="0" damping="0"/>
          <inertial pos="0 0 -0.1" mass="0.1" diaginertia="5.760000000000002e-06 5.760000000000002e-06 5.760000000000002e-06"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
          <geom type="sphere" pos="0 0 -0.1" size="0.012"/>
          <site name="tip" pos="0 0 -0.1" size="0.005" rgba="0 0 1 1"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
