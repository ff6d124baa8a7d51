<mujoco model="whip">
  <!-- preset 'short': Table 7.1 short whip (12 DOF), exported by whip. Joint angles are relative: at q = 0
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
    <site name="target" pos="1.595 0 0" size="0.01" rgba="1 0 0 1"/>
    <body name="upper_arm" pos="0 0 0">
      <joint name="shoulder" axis="0 -1 0" stiffness="0" damping="0"/>
      <inertial pos="0 0 -0.129" mass="1.595" diaginertia="0.011917 0.011937 0.001325"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.294" size="0.004"/>
      <body name="forearm" pos="0 0 -0.294">
        <joint name="elbow" axis="0 -1 0" stiffness="0" damping="0"/>
        <inertial pos="0 0 -0.112" mass="0.869" diaginertia="0.004765 0.004855 0.000472"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.291" size="0.004"/>
        <body name="node_1" pos="0 0 -0.291">
          <joint name="node_1" axis="0 -1 0" stiffness="0" damping="0"/>
          <inertial pos="0 0 -0.1" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
          <geom type="sphere" pos="0 0 -0.1" size="0.008"/>
          <body name="node_2" pos="0 0 -0.1">
            <joint name="node_2" axis="0 -1 0" stiffness="0.05" damping="0.005"/>
            <inertial pos="0 0 -0.1" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
            <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
            <geom type="sphere" pos="0 0 -0.1" size="0.008"/>
            <body name="node_3" pos="0 0 -0.1">
              <joint name="node_3" axis="0 -1 0" stiffness="0.05" damping="0.005"/>
              <inertial pos="0 0 -0.1" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
              <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
              <geom type="sphere" pos="0 0 -0.1" size="0.008"/>
              <body name="node_4" pos="0 0 -0.1">
                <joint name="node_4" axis="0 -1 0" stiffness="0.05" damping="0.005"/>
                <inertial pos="0 0 -0.1" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
                <geom type="sphere" pos="0 0 -0.1" size="0.008"/>
                <body name="node_5" pos="0 0 -0.1">
                  <joint name="node_5" axis="0 -1 0" stiffness="0.05" damping="0.005"/>
                  <inertial pos="0 0 -0.1" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                  <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
                  <geom type="sphere" pos="0 0 -0.1" size="0.008"/>
                  <body name="node_6" pos="0 0 -0.1">
                    <joint name="node_6" axis="0 -1 0" stiffness="0.05" damping="0.005"/>
                    <inertial pos="0 0 -0.1" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                    <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
                    <geom type="sphere" pos="0 0 -0.1" size="0.008"/>
                    <body name="node_7" pos="0 0 -0.1">
                      <joint name="node_7" axis="0 -1 0" stiffness="0.05" damping="0.005"/>
                      <inertial pos="0 0 -0.1" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                      <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
                      <geom type="sphere" pos="0 0 -0.1" size="0.008"/>
                      <body name="node_8" pos="0 0 -0.1">
                        <joint name="node_8" axis="0 -1 0" stiffness="0.05" damping="0.005"/>
                        <inertial pos="0 0 -0.1" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                        <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
                        <geom type="sphere" pos="0 0 -0.1" size="0.008"/>
                        <body name="node_9" pos="0 0 -0.1">
                          <joint name="node_9" axis="0 -1 0" stiffness="0.05" damping="0.005"/>
                          <inertial pos="0 0 -0.1" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                          <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
                          <geom type="sphere" pos="0 0 -0.1" size="0.008"/>
                          <body name="node_10" pos="0 0 -0.1">
                            <joint name="node_10" axis="0 -1 0" stiffness="0.05" damping="0.005"/>
                            <inertial pos="0 0 -0.1" mass="0.1" diaginertia="1e-12 1e-12 1e-12"/>
                            <geom type="capsule" fromto="0 0 0 0 0 -0.1" size="0.004"/>
                            <geom type="sphere" pos="0 0 -0.1" size="0.008"/>
                            <site name="tip" pos="0 0 -0.1" size="0.005" rgba="0 0 1 1"/>
                          </body>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
