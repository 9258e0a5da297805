<!--
  Franka Emika Panda with a bio-ink print head, written by hand from
  docs/panda.md (no third-party model files):
  - body offsets: the "parent-to-child offsets" table (modified DH chain), each
    child frame's z axis being its joint axis; quaternion (1, +-1, 0, 0) is
    written normalised to 17 digits so that the chain matches the URDF
    (assets/panda/panda_printhead.urdf) to machine precision;
  - inertials: Gaz et al. (2019), in each link's frame;
  - joint ranges and actuator torque ranges: the limits table; velocity,
    acceleration, jerk and torque rate limits, which MJCF has no field for, are
    custom numerics;
  - the tool frame is the site "nozzle": 0.12 m along the flange z, z axis
    pointing from the nozzle to the surface, as panda_tool in the URDF.
  Joint friction is not modelled by MuJoCo (no frictionloss): the plant
  (app/sim/plant.cpp) applies Gaz et al.'s friction model through qfrc_applied.
  The skin mesh is added at load time by ppfc::app::load_scene (app/sim/scene.cpp).
  Units: m, rad, kg, kg m^2, Nm.
-->
<mujoco model="panda_printhead">
  <!-- bodies without an <inertial> are massless; geoms never add mass -->
  <compiler angle="radian" inertiafromgeom="false"/>

  <!-- 1 kHz physics. Euler: MuJoCo 2.2's Euler integrates the joint damping
       implicitly in velocity, with the armature in the mass matrix, and unlike
       RK4 it allows mj_step1/mj_step2, so the joint controller sees the state
       and bias forces of each step. The implicit integrator also
       differentiates the bias forces, at twice the cost of the step; at
       printing speeds the nominal run's metrics agree to 4 digits
       (docs/performance.md).
       Contacts are off: nothing here may collide (the app counts nozzle-skin
       contacts geometrically, MuJoCo would collide the concave skin as its
       convex hull), and the collision pass would cost a fifth of each step. -->
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81">
    <flag contact="disable"/>
  </option>
  <!-- With contacts off the only constraints are the 7 joint limits. MuJoCo's
       default njmax (500) sizes mjData's stack at 10 MB, which the compiler,
       mj_makeData and every mj_resetData clear: a tenth of a run's set-up
       (docs/performance.md). -->
  <size njmax="64" nconmax="16"/>

  <visual>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
    <quality shadowsize="4096"/>
    <global offwidth="1920" offheight="1080"/>
  </visual>

  <custom>
    <!-- limits that MJCF has no field for (docs/panda.md) -->
    <numeric name="joint_velocity_limit" data="2.1750 2.1750 2.1750 2.1750 2.6100 2.6100 2.6100"/>
    <numeric name="joint_acceleration_limit" data="15 7.5 10 12.5 15 20 20"/>
    <numeric name="joint_jerk_limit" data="7500 3750 5000 6250 7500 10000 10000"/>
    <numeric name="torque_rate_limit" data="1000"/>
  </custom>

  <default>
    <!-- armature 0.1 kg m^2 and damping 1 Nm s/rad per joint: the values
         commonly used for Panda simulation models (docs/panda.md) -->
    <joint type="hinge" axis="0 0 1" limited="true" armature="0.1" damping="1" frictionloss="0"/>
    <motor ctrllimited="true" gear="1"/>
    <default class="arm">
      <!-- the arm collides with nothing (not with itself, not with the skin) -->
      <geom contype="0" conaffinity="0" group="1" rgba="0.95 0.95 0.95 1"/>
      <default class="arm_grey">
        <geom rgba="0.25 0.25 0.27 1"/>
      </default>
    </default>
    <default class="head">
      <geom contype="0" conaffinity="0" group="2" rgba="0.55 0.56 0.58 1"/>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.32 0.33 0.35" rgb2="0.28 0.29 0.31"
             width="512" height="512"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="table" rgba="0.62 0.55 0.47 1" reflectance="0.02"/>
  </asset>

  <worldbody>
    <light name="top" pos="0.4 0 2.2" dir="0 0 -1" directional="false" diffuse="0.6 0.6 0.6"
           castshadow="true"/>
    <light name="side" pos="1.5 -1.5 1.5" dir="-1 1 -1" diffuse="0.3 0.3 0.3" castshadow="false"/>

    <camera name="closeup" pos="0.85 -0.45 0.5"
            xyaxes="0.7474 0.6644 0 -0.3339 0.3756 0.8645" fovy="40"/>
    <camera name="wide" pos="1.9 -1.5 1.3" xyaxes="0.6727 0.7399 0 -0.2769 0.2518 0.9273"
            fovy="45"/>

    <!-- floor and a table whose top is the robot's base plane (z = 0) -->
    <geom name="floor" type="plane" pos="0 0 -0.75" size="3 3 0.05" material="floor"
          contype="1" conaffinity="1"/>
    <geom name="table" type="box" pos="0.3 0 -0.02" size="0.6 0.5 0.02" material="table"
          contype="1" conaffinity="1"/>

    <!-- base (link0): fixed to the table -->
    <body name="link0" pos="0 0 0">
      <inertial pos="-0.041018 -0.00014 0.049974" mass="0.629769"
                fullinertia="0.00315 0.00388 0.004285 8.2904e-7 0.00015 8.2299e-6"/>
      <geom class="arm" type="cylinder" pos="-0.02 0 0.07" size="0.09 0.07"/>
      <geom class="arm" type="capsule" fromto="0 0 0.1 0 0 0.2" size="0.065"/>

      <body name="link1" pos="0 0 0.333" quat="1 0 0 0">
        <inertial pos="0.003875 0.002081 -0.04762" mass="4.970684"
                  fullinertia="0.70337 0.70661 0.009117 -0.000139 0.006772 0.019169"/>
        <joint name="panda_joint1" range="-2.8973 2.8973"/>
        <geom class="arm" type="capsule" fromto="0 0 -0.14 0 0 -0.03" size="0.065"/>
        <geom class="arm_grey" type="cylinder" pos="0 0 -0.125" size="0.066 0.01"/>

        <body name="link2" pos="0 0 0" quat="0.70710678118654752 -0.70710678118654752 0 0">
          <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926"
                    fullinertia="0.007962 0.02811 0.025995 -0.003925 0.010254 0.000704"/>
          <joint name="panda_joint2" range="-1.7628 1.7628"/>
          <geom class="arm" type="cylinder" pos="0 0 0" size="0.065 0.065"/>
          <geom class="arm" type="capsule" fromto="0 -0.03 0 0 -0.2 0" size="0.06"/>

          <body name="link3" pos="0 -0.316 0" quat="0.70710678118654752 0.70710678118654752 0 0">
            <inertial pos="0.027518 0.039252 -0.066502" mass="3.228604"
                      fullinertia="0.037242 0.036155 0.01083 -0.004761 -0.011396 -0.012805"/>
            <joint name="panda_joint3" range="-2.8973 2.8973"/>
            <geom class="arm" type="capsule" fromto="0 0 -0.12 0 0 -0.02" size="0.06"/>
            <geom class="arm_grey" type="cylinder" pos="0 0 -0.11" size="0.061 0.01"/>
            <geom class="arm" type="capsule" fromto="0 0 -0.02 0.07 0 0" size="0.055"/>

            <body name="link4" pos="0.0825 0 0" quat="0.70710678118654752 0.70710678118654752 0 0">
              <inertial pos="-0.05317 0.104419 0.027454" mass="3.587895"
                        fullinertia="0.025853 0.019552 0.028323 0.007796 -0.001332 0.008641"/>
              <joint name="panda_joint4" range="-3.0718 -0.0698"/>
              <geom class="arm" type="cylinder" pos="0 0 0" size="0.06 0.06"/>
              <geom class="arm" type="capsule" fromto="0 0.03 0 -0.0825 0.1 0" size="0.055"/>

              <body name="link5" pos="-0.0825 0.384 0"
                    quat="0.70710678118654752 -0.70710678118654752 0 0">
                <inertial pos="-0.011953 0.041065 -0.038437" mass="1.225946"
                          fullinertia="0.035549 0.029474 0.008627 -0.002117 -0.004037 0.000229"/>
                <joint name="panda_joint5" range="-2.8973 2.8973"/>
                <geom class="arm" type="capsule" fromto="0 0 -0.27 0 0 -0.08" size="0.05"/>
                <geom class="arm_grey" type="cylinder" pos="0 0 -0.255" size="0.051 0.01"/>
                <geom class="arm" type="capsule" fromto="0 0.02 -0.08 0 0.06 0" size="0.045"/>

                <body name="link6" pos="0 0 0" quat="0.70710678118654752 0.70710678118654752 0 0">
                  <inertial pos="0.060149 -0.014117 -0.010517" mass="1.666555"
                            fullinertia="0.001964 0.004354 0.005433 0.000109 -0.001158 0.000341"/>
                  <joint name="panda_joint6" range="-0.0175 3.7525"/>
                  <geom class="arm" type="cylinder" pos="0 0 -0.01" size="0.05 0.055"/>
                  <geom class="arm" type="capsule" fromto="0 0 0 0.07 0 0" size="0.045"/>

                  <body name="link7" pos="0.088 0 0"
                        quat="0.70710678118654752 0.70710678118654752 0 0">
                    <inertial pos="0.010517 -0.004252 0.061597" mass="0.735522"
                              fullinertia="0.012516 0.010027 0.004815 -0.000428 -0.001196 -0.000741"/>
                    <joint name="panda_joint7" range="-2.8973 2.8973"/>
                    <geom class="arm" type="cylinder" pos="0 0 0.03" size="0.045 0.06"/>
                    <geom class="arm_grey" type="cylinder" pos="0 0 0.095" size="0.04 0.012"/>

                    <!-- flange: the last row of the DH table -->
                    <body name="flange" pos="0 0 0.107" quat="1 0 0 0">
                      <geom class="arm_grey" type="cylinder" pos="0 0 0.003" size="0.031 0.003"/>

                      <!-- print head: syringe barrel and nozzle; every geom the
                           rangefinder must not see is on this body, the one its
                           site is attached to (mj_ray excludes that body).
                           Mass: an assumed 0.3 kg barrel, a solid cylinder -->
                      <body name="print_head" pos="0 0 0" quat="1 0 0 0">
                        <inertial pos="0 0 0.05" mass="0.3" diaginertia="2.8e-4 2.8e-4 6e-5"/>
                        <geom name="barrel" class="head" type="cylinder" pos="0 0 0.056"
                              size="0.02 0.05"/>
                        <geom name="cone" class="head" type="cylinder" pos="0 0 0.108"
                              size="0.006 0.002"/>
                        <geom name="needle" class="head" type="cylinder" pos="0 0 0.115"
                              size="0.0008 0.005" rgba="0.8 0.8 0.82 1"/>
                        <geom name="sensor_housing" class="head" type="box" pos="0.03 0 0.1"
                              size="0.008 0.008 0.012" rgba="0.15 0.15 0.17 1"/>
                        <!-- tool frame = the URDF's panda_tool -->
                        <site name="nozzle" pos="0 0 0.12" quat="1 0 0 0" size="0.001"
                              rgba="1 0.2 0.2 1"/>
                        <!-- the rangefinder measures along its +z, the tool axis;
                             load_scene moves it to the scenario's offset from the nozzle -->
                        <site name="rangefinder" pos="0.03 0 0.112" quat="1 0 0 0" size="0.002"
                              rgba="0.2 0.8 0.2 1"/>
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

    <!-- skin: load_scene adds the skin body (mesh "skin") here at load time -->
  </worldbody>

  <actuator>
    <motor name="panda_motor1" joint="panda_joint1" ctrlrange="-87 87"/>
    <motor name="panda_motor2" joint="panda_joint2" ctrlrange="-87 87"/>
    <motor name="panda_motor3" joint="panda_joint3" ctrlrange="-87 87"/>
    <motor name="panda_motor4" joint="panda_joint4" ctrlrange="-87 87"/>
    <motor name="panda_motor5" joint="panda_joint5" ctrlrange="-12 12"/>
    <motor name="panda_motor6" joint="panda_joint6" ctrlrange="-12 12"/>
    <motor name="panda_motor7" joint="panda_joint7" ctrlrange="-12 12"/>
  </actuator>

  <sensor>
    <rangefinder name="range" site="rangefinder"/>
  </sensor>
</mujoco>
