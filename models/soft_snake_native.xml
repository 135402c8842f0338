<mujoco model="soft_snake_3x10_native_equality">
  <compiler angle="radian" autolimits="true" />
  <option timestep="0.00416666666667" integrator="Euler" gravity="0 0 -9.81" solver="CG" density="1000" viscosity="0">
    <flag island="disable" midphase="disable" />
  </option>
  <size memory="8M" />
  <default>
    <default class="slide">
      <joint type="slide" axis="0 0 1" damping="1800" stiffness="444840.885715" />
    </default>
    <default class="hinge">
      <joint type="hinge" axis="0 -1 0" pos="0 0 -0.009125" damping="0.28125" stiffness="69.506388393" />
    </default>
    <default class="slide_rev">
      <joint type="slide" axis="0 0 -1" damping="1800" stiffness="444840.885715" />
    </default>
    <default class="hinge_rev">
      <joint type="hinge" axis="0 1 0" pos="0 0 0.005875" damping="0.28125" stiffness="69.506388393" />
    </default>
    <default class="link">
      <geom type="capsule" size="0.0125" material="skin" contype="0" conaffinity="0" group="1" mass="0" />
    </default>
    <default class="actuator_site">
      <site size="0.002" />
    </default>
    <default class="skin">
      <site size="0.0015" rgba="0.9 0.9 0.9 1" group="2" />
    </default>
    <default class="actuator">
      <tendon stiffness="-20342.0442858" damping="0" springlength="0" width="0.002" />
      <general gainprm="41.1666666667" ctrlrange="0 3" />
    </default>
    <default class="support">
      <site size="0.0005" group="4" rgba="0.2 0.6 1 1" />
      <general gainprm="0" biastype="affine" forcelimited="true" forcerange="0 1000000000" ctrllimited="false" group="4" />
    </default>
    <default class="drag">
      <geom type="ellipsoid" contype="0" conaffinity="0" mass="0" size="0.000316227766017 0.00316227766017 0.000316227766017" group="5" fluidshape="ellipsoid" />
    </default>
  </default>
  <asset>
    <material name="skin" rgba="0.85 0.45 0.2 1" />
  </asset>
  <worldbody>
    <body name="link15" pos="0.225 0 0" quat="0.5 0.5 0.5 0.5">
      <freejoint name="base" />
      <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
      <geom name="capsule15" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
      <site name="act1_15" class="actuator_site" pos="0.0125 0 0" />
      <site name="act2_15" class="actuator_site" pos="-0.0125 0 0" />
      <geom name="drag15" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
      <body name="link14" pos="0 0 -0.015">
        <joint name="hinge15" class="hinge_rev" />
        <joint name="slide15" class="slide_rev" />
        <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
        <geom name="capsule14" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
        <site name="act1_14" class="actuator_site" pos="0.0125 0 0" />
        <site name="act2_14" class="actuator_site" pos="-0.0125 0 0" />
        <site name="support14_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
        <site name="support14_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
        <geom name="drag14" class="drag" pos="-1.95156391047e-18 -0.0118882064537 2.6645352591e-17" fluidcoef="31.8309886184 0 0 0 0" />
        <body name="link13" pos="0 0 -0.015">
          <joint name="hinge14" class="hinge_rev" />
          <joint name="slide14" class="slide_rev" />
          <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
          <geom name="capsule13" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
          <site name="act1_13" class="actuator_site" pos="0.0125 0 0" />
          <site name="act2_13" class="actuator_site" pos="-0.0125 0 0" />
          <geom name="drag13" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
          <body name="link12" pos="0 0 -0.015">
            <joint name="hinge13" class="hinge_rev" />
            <joint name="slide13" class="slide_rev" />
            <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
            <geom name="capsule12" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
            <site name="act1_12" class="actuator_site" pos="0.0125 0 0" />
            <site name="act2_12" class="actuator_site" pos="-0.0125 0 0" />
            <site name="support12_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
            <site name="support12_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
            <geom name="drag12" class="drag" pos="-1.95156391047e-18 -0.0118882064537 2.6645352591e-17" fluidcoef="31.8309886184 0 0 0 0" />
            <body name="link11" pos="0 0 -0.015">
              <joint name="hinge12" class="hinge_rev" />
              <joint name="slide12" class="slide_rev" />
              <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
              <geom name="capsule11" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
              <site name="act1_11" class="actuator_site" pos="0.0125 0 0" />
              <site name="act2_11" class="actuator_site" pos="-0.0125 0 0" />
              <geom name="drag11" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
              <body name="link10" pos="0 0 -0.015">
                <joint name="hinge11" class="hinge_rev" />
                <joint name="slide11" class="slide_rev" />
                <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                <geom name="capsule10" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                <site name="act1_10" class="actuator_site" pos="0.0125 0 0" />
                <site name="act2_10" class="actuator_site" pos="-0.0125 0 0" />
                <site name="support10_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                <site name="support10_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                <geom name="drag10" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                <body name="link9" pos="0 0 -0.015">
                  <joint name="hinge10" class="hinge_rev" />
                  <joint name="slide10" class="slide_rev" />
                  <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                  <geom name="capsule9" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                  <site name="act1_9" class="actuator_site" pos="0.0125 0 0" />
                  <site name="act2_9" class="actuator_site" pos="-0.0125 0 0" />
                  <geom name="drag9" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                  <body name="link8" pos="0 0 -0.015">
                    <joint name="hinge9" class="hinge_rev" />
                    <joint name="slide9" class="slide_rev" />
                    <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                    <geom name="capsule8" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                    <site name="act1_8" class="actuator_site" pos="0.0125 0 0" />
                    <site name="act2_8" class="actuator_site" pos="-0.0125 0 0" />
                    <site name="support8_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                    <site name="support8_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                    <geom name="drag8" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                    <body name="link7" pos="0 0 -0.015">
                      <joint name="hinge8" class="hinge_rev" />
                      <joint name="slide8" class="slide_rev" />
                      <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                      <geom name="capsule7" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                      <site name="act1_7" class="actuator_site" pos="0.0125 0 0" />
                      <site name="act2_7" class="actuator_site" pos="-0.0125 0 0" />
                      <geom name="drag7" class="drag" pos="-1.95156391047e-18 -0.0118882064537 1.33226762955e-17" fluidcoef="31.8309886184 0 0 0 0" />
                      <body name="link6" pos="0 0 -0.015">
                        <joint name="hinge7" class="hinge_rev" />
                        <joint name="slide7" class="slide_rev" />
                        <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                        <geom name="capsule6" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                        <site name="act1_6" class="actuator_site" pos="0.0125 0 0" />
                        <site name="act2_6" class="actuator_site" pos="-0.0125 0 0" />
                        <site name="support6_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                        <site name="support6_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                        <geom name="drag6" class="drag" pos="-1.95156391047e-18 -0.0118882064537 1.33226762955e-17" fluidcoef="31.8309886184 0 0 0 0" />
                        <body name="link5" pos="0 0 -0.015">
                          <joint name="hinge6" class="hinge_rev" />
                          <joint name="slide6" class="slide_rev" />
                          <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                          <geom name="capsule5" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                          <site name="act1_5" class="actuator_site" pos="0.0125 0 0" />
                          <site name="act2_5" class="actuator_site" pos="-0.0125 0 0" />
                          <geom name="drag5" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                          <body name="link4" pos="0 0 -0.015">
                            <joint name="hinge5" class="hinge_rev" />
                            <joint name="slide5" class="slide_rev" />
                            <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                            <geom name="capsule4" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                            <site name="act1_4" class="actuator_site" pos="0.0125 0 0" />
                            <site name="act2_4" class="actuator_site" pos="-0.0125 0 0" />
                            <site name="support4_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                            <site name="support4_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                            <geom name="drag4" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                            <body name="link3" pos="0 0 -0.015">
                              <joint name="hinge4" class="hinge_rev" />
                              <joint name="slide4" class="slide_rev" />
                              <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                              <geom name="capsule3" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                              <site name="act1_3" class="actuator_site" pos="0.0125 0 0" />
                              <site name="act2_3" class="actuator_site" pos="-0.0125 0 0" />
                              <geom name="drag3" class="drag" pos="-1.95156391047e-18 -0.0118882064537 6.66133814775e-18" fluidcoef="31.8309886184 0 0 0 0" />
                              <body name="link2" pos="0 0 -0.015">
                                <joint name="hinge3" class="hinge_rev" />
                                <joint name="slide3" class="slide_rev" />
                                <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                                <geom name="capsule2" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                                <site name="act1_2" class="actuator_site" pos="0.0125 0 0" />
                                <site name="act2_2" class="actuator_site" pos="-0.0125 0 0" />
                                <site name="support2_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                                <site name="support2_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                                <geom name="drag2" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                                <body name="link1" pos="0 0 -0.015">
                                  <joint name="hinge2" class="hinge_rev" />
                                  <joint name="slide2" class="slide_rev" />
                                  <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                                  <geom name="capsule1" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                                  <site name="act1_1" class="actuator_site" pos="0.0125 0 0" />
                                  <site name="act2_1" class="actuator_site" pos="-0.0125 0 0" />
                                  <geom name="drag1" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                                  <body name="link0" pos="0 0 -0.015">
                                    <joint name="hinge1" class="hinge_rev" />
                                    <joint name="slide1" class="slide_rev" />
                                    <inertial pos="0 0 0.00375" mass="0.005" diaginertia="2.1875e-07 2.1875e-07 3.90625e-07" />
                                    <geom name="capsule0" class="link" fromto="0 0 0 0 0 0.0075" />
                                    <site name="act1_0" class="actuator_site" pos="0.0125 0 0" />
                                    <site name="act2_0" class="actuator_site" pos="-0.0125 0 0" />
                                    <site name="support0_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                                    <site name="support0_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                                    <geom name="drag0" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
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
          </body>
        </body>
      </body>
      <body name="link16" pos="0 0 0.015">
        <joint name="slide16" class="slide" />
        <joint name="hinge16" class="hinge" />
        <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
        <geom name="capsule16" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
        <site name="act1_16" class="actuator_site" pos="0.0125 0 0" />
        <site name="act2_16" class="actuator_site" pos="-0.0125 0 0" />
        <site name="support16_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
        <site name="support16_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
        <geom name="drag16" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
        <body name="link17" pos="0 0 0.015">
          <joint name="slide17" class="slide" />
          <joint name="hinge17" class="hinge" />
          <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
          <geom name="capsule17" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
          <site name="act1_17" class="actuator_site" pos="0.0125 0 0" />
          <site name="act2_17" class="actuator_site" pos="-0.0125 0 0" />
          <geom name="drag17" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
          <body name="link18" pos="0 0 0.015">
            <joint name="slide18" class="slide" />
            <joint name="hinge18" class="hinge" />
            <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
            <geom name="capsule18" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
            <site name="act1_18" class="actuator_site" pos="0.0125 0 0" />
            <site name="act2_18" class="actuator_site" pos="-0.0125 0 0" />
            <site name="support18_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
            <site name="support18_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
            <geom name="drag18" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
            <body name="link19" pos="0 0 0.015">
              <joint name="slide19" class="slide" />
              <joint name="hinge19" class="hinge" />
              <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
              <geom name="capsule19" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
              <site name="act1_19" class="actuator_site" pos="0.0125 0 0" />
              <site name="act2_19" class="actuator_site" pos="-0.0125 0 0" />
              <geom name="drag19" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
              <body name="link20" pos="0 0 0.015">
                <joint name="slide20" class="slide" />
                <joint name="hinge20" class="hinge" />
                <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                <geom name="capsule20" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                <site name="act1_20" class="actuator_site" pos="0.0125 0 0" />
                <site name="act2_20" class="actuator_site" pos="-0.0125 0 0" />
                <site name="support20_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                <site name="support20_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                <geom name="drag20" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                <body name="link21" pos="0 0 0.015">
                  <joint name="slide21" class="slide" />
                  <joint name="hinge21" class="hinge" />
                  <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                  <geom name="capsule21" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                  <site name="act1_21" class="actuator_site" pos="0.0125 0 0" />
                  <site name="act2_21" class="actuator_site" pos="-0.0125 0 0" />
                  <geom name="drag21" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                  <body name="link22" pos="0 0 0.015">
                    <joint name="slide22" class="slide" />
                    <joint name="hinge22" class="hinge" />
                    <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                    <geom name="capsule22" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                    <site name="act1_22" class="actuator_site" pos="0.0125 0 0" />
                    <site name="act2_22" class="actuator_site" pos="-0.0125 0 0" />
                    <site name="support22_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                    <site name="support22_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                    <geom name="drag22" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                    <body name="link23" pos="0 0 0.015">
                      <joint name="slide23" class="slide" />
                      <joint name="hinge23" class="hinge" />
                      <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                      <geom name="capsule23" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                      <site name="act1_23" class="actuator_site" pos="0.0125 0 0" />
                      <site name="act2_23" class="actuator_site" pos="-0.0125 0 0" />
                      <geom name="drag23" class="drag" pos="-1.95156391047e-18 -0.0118882064537 5.3290705182e-17" fluidcoef="31.8309886184 0 0 0 0" />
                      <body name="link24" pos="0 0 0.015">
                        <joint name="slide24" class="slide" />
                        <joint name="hinge24" class="hinge" />
                        <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                        <geom name="capsule24" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                        <site name="act1_24" class="actuator_site" pos="0.0125 0 0" />
                        <site name="act2_24" class="actuator_site" pos="-0.0125 0 0" />
                        <site name="support24_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                        <site name="support24_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                        <geom name="drag24" class="drag" pos="-1.95156391047e-18 -0.0118882064537 5.3290705182e-17" fluidcoef="31.8309886184 0 0 0 0" />
                        <body name="link25" pos="0 0 0.015">
                          <joint name="slide25" class="slide" />
                          <joint name="hinge25" class="hinge" />
                          <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                          <geom name="capsule25" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                          <site name="act1_25" class="actuator_site" pos="0.0125 0 0" />
                          <site name="act2_25" class="actuator_site" pos="-0.0125 0 0" />
                          <geom name="drag25" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                          <body name="link26" pos="0 0 0.015">
                            <joint name="slide26" class="slide" />
                            <joint name="hinge26" class="hinge" />
                            <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                            <geom name="capsule26" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                            <site name="act1_26" class="actuator_site" pos="0.0125 0 0" />
                            <site name="act2_26" class="actuator_site" pos="-0.0125 0 0" />
                            <site name="support26_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                            <site name="support26_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                            <geom name="drag26" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                            <body name="link27" pos="0 0 0.015">
                              <joint name="slide27" class="slide" />
                              <joint name="hinge27" class="hinge" />
                              <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                              <geom name="capsule27" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                              <site name="act1_27" class="actuator_site" pos="0.0125 0 0" />
                              <site name="act2_27" class="actuator_site" pos="-0.0125 0 0" />
                              <geom name="drag27" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
                              <body name="link28" pos="0 0 0.015">
                                <joint name="slide28" class="slide" />
                                <joint name="hinge28" class="hinge" />
                                <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                                <geom name="capsule28" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                                <site name="act1_28" class="actuator_site" pos="0.0125 0 0" />
                                <site name="act2_28" class="actuator_site" pos="-0.0125 0 0" />
                                <site name="support28_7" class="support" pos="-0.00386271242969 -0.0118882064537 0.0075" />
                                <site name="support28_8" class="support" pos="0.00386271242969 -0.0118882064537 0.0075" />
                                <geom name="drag28" class="drag" pos="-1.95156391047e-18 -0.0118882064537 5.3290705182e-17" fluidcoef="31.8309886184 0 0 0 0" />
                                <body name="link29" pos="0 0 0.015">
                                  <joint name="slide29" class="slide" />
                                  <joint name="hinge29" class="hinge" />
                                  <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                                  <geom name="capsule29" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                                  <site name="act1_29" class="actuator_site" pos="0.0125 0 0" />
                                  <site name="act2_29" class="actuator_site" pos="-0.0125 0 0" />
                                  <geom name="drag29" class="drag" pos="-1.95156391047e-18 -0.0118882064537 5.3290705182e-17" fluidcoef="31.8309886184 0 0 0 0" />
                                  <body name="link30" pos="0 0 0.015">
                                    <joint name="slide30" class="slide" />
                                    <joint name="hinge30" class="hinge" />
                                    <inertial pos="0 0 -0.00375" mass="0.005" diaginertia="2.1875e-07 2.1875e-07 3.90625e-07" />
                                    <geom name="capsule30" class="link" fromto="0 0 -0.0075 0 0 0" />
                                    <site name="act1_30" class="actuator_site" pos="0.0125 0 0" />
                                    <site name="act2_30" class="actuator_site" pos="-0.0125 0 0" />
                                    <site name="support30_7" class="support" pos="-0.00386271242969 -0.0118882064537 0" />
                                    <site name="support30_8" class="support" pos="0.00386271242969 -0.0118882064537 0" />
                                    <geom name="drag30" class="drag" pos="-1.95156391047e-18 -0.0118882064537 0" fluidcoef="31.8309886184 0 0 0 0" />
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
          </body>
        </body>
      </body>
    </body>
    <site name="surface" class="support" pos="0 0 0" />
  </worldbody>
  <tendon>
    <fixed name="actuator11" class="actuator">
      <joint joint="slide1" coef="1" />
      <joint joint="hinge1" coef="0.0125" />
      <joint joint="slide2" coef="1" />
      <joint joint="hinge2" coef="0.0125" />
      <joint joint="slide3" coef="1" />
      <joint joint="hinge3" coef="0.0125" />
      <joint joint="slide4" coef="1" />
      <joint joint="hinge4" coef="0.0125" />
      <joint joint="slide5" coef="1" />
      <joint joint="hinge5" coef="0.0125" />
      <joint joint="slide6" coef="1" />
      <joint joint="hinge6" coef="0.0125" />
      <joint joint="slide7" coef="1" />
      <joint joint="hinge7" coef="0.0125" />
      <joint joint="slide8" coef="1" />
      <joint joint="hinge8" coef="0.0125" />
      <joint joint="slide9" coef="1" />
      <joint joint="hinge9" coef="0.0125" />
      <joint joint="slide10" coef="1" />
      <joint joint="hinge10" coef="0.0125" />
    </fixed>
    <fixed name="actuator12" class="actuator">
      <joint joint="slide1" coef="1" />
      <joint joint="hinge1" coef="-0.0125" />
      <joint joint="slide2" coef="1" />
      <joint joint="hinge2" coef="-0.0125" />
      <joint joint="slide3" coef="1" />
      <joint joint="hinge3" coef="-0.0125" />
      <joint joint="slide4" coef="1" />
      <joint joint="hinge4" coef="-0.0125" />
      <joint joint="slide5" coef="1" />
      <joint joint="hinge5" coef="-0.0125" />
      <joint joint="slide6" coef="1" />
      <joint joint="hinge6" coef="-0.0125" />
      <joint joint="slide7" coef="1" />
      <joint joint="hinge7" coef="-0.0125" />
      <joint joint="slide8" coef="1" />
      <joint joint="hinge8" coef="-0.0125" />
      <joint joint="slide9" coef="1" />
      <joint joint="hinge9" coef="-0.0125" />
      <joint joint="slide10" coef="1" />
      <joint joint="hinge10" coef="-0.0125" />
    </fixed>
    <fixed name="actuator21" class="actuator">
      <joint joint="slide11" coef="1" />
      <joint joint="hinge11" coef="0.0125" />
      <joint joint="slide12" coef="1" />
      <joint joint="hinge12" coef="0.0125" />
      <joint joint="slide13" coef="1" />
      <joint joint="hinge13" coef="0.0125" />
      <joint joint="slide14" coef="1" />
      <joint joint="hinge14" coef="0.0125" />
      <joint joint="slide15" coef="1" />
      <joint joint="hinge15" coef="0.0125" />
      <joint joint="slide16" coef="1" />
      <joint joint="hinge16" coef="0.0125" />
      <joint joint="slide17" coef="1" />
      <joint joint="hinge17" coef="0.0125" />
      <joint joint="slide18" coef="1" />
      <joint joint="hinge18" coef="0.0125" />
      <joint joint="slide19" coef="1" />
      <joint joint="hinge19" coef="0.0125" />
      <joint joint="slide20" coef="1" />
      <joint joint="hinge20" coef="0.0125" />
    </fixed>
    <fixed name="actuator22" class="actuator">
      <joint joint="slide11" coef="1" />
      <joint joint="hinge11" coef="-0.0125" />
      <joint joint="slide12" coef="1" />
      <joint joint="hinge12" coef="-0.0125" />
      <joint joint="slide13" coef="1" />
      <joint joint="hinge13" coef="-0.0125" />
      <joint joint="slide14" coef="1" />
      <joint joint="hinge14" coef="-0.0125" />
      <joint joint="slide15" coef="1" />
      <joint joint="hinge15" coef="-0.0125" />
      <joint joint="slide16" coef="1" />
      <joint joint="hinge16" coef="-0.0125" />
      <joint joint="slide17" coef="1" />
      <joint joint="hinge17" coef="-0.0125" />
      <joint joint="slide18" coef="1" />
      <joint joint="hinge18" coef="-0.0125" />
      <joint joint="slide19" coef="1" />
      <joint joint="hinge19" coef="-0.0125" />
      <joint joint="slide20" coef="1" />
      <joint joint="hinge20" coef="-0.0125" />
    </fixed>
    <fixed name="actuator31" class="actuator">
      <joint joint="slide21" coef="1" />
      <joint joint="hinge21" coef="0.0125" />
      <joint joint="slide22" coef="1" />
      <joint joint="hinge22" coef="0.0125" />
      <joint joint="slide23" coef="1" />
      <joint joint="hinge23" coef="0.0125" />
      <joint joint="slide24" coef="1" />
      <joint joint="hinge24" coef="0.0125" />
      <joint joint="slide25" coef="1" />
      <joint joint="hinge25" coef="0.0125" />
      <joint joint="slide26" coef="1" />
      <joint joint="hinge26" coef="0.0125" />
      <joint joint="slide27" coef="1" />
      <joint joint="hinge27" coef="0.0125" />
      <joint joint="slide28" coef="1" />
      <joint joint="hinge28" coef="0.0125" />
      <joint joint="slide29" coef="1" />
      <joint joint="hinge29" coef="0.0125" />
      <joint joint="slide30" coef="1" />
      <joint joint="hinge30" coef="0.0125" />
    </fixed>
    <fixed name="actuator32" class="actuator">
      <joint joint="slide21" coef="1" />
      <joint joint="hinge21" coef="-0.0125" />
      <joint joint="slide22" coef="1" />
      <joint joint="hinge22" coef="-0.0125" />
      <joint joint="slide23" coef="1" />
      <joint joint="hinge23" coef="-0.0125" />
      <joint joint="slide24" coef="1" />
      <joint joint="hinge24" coef="-0.0125" />
      <joint joint="slide25" coef="1" />
      <joint joint="hinge25" coef="-0.0125" />
      <joint joint="slide26" coef="1" />
      <joint joint="hinge26" coef="-0.0125" />
      <joint joint="slide27" coef="1" />
      <joint joint="hinge27" coef="-0.0125" />
      <joint joint="slide28" coef="1" />
      <joint joint="hinge28" coef="-0.0125" />
      <joint joint="slide29" coef="1" />
      <joint joint="hinge29" coef="-0.0125" />
      <joint joint="slide30" coef="1" />
      <joint joint="hinge30" coef="-0.0125" />
    </fixed>
  </tendon>
  <actuator>
    <general name="pressure11" class="actuator" tendon="actuator11" />
    <general name="pressure12" class="actuator" tendon="actuator12" />
    <general name="pressure21" class="actuator" tendon="actuator21" />
    <general name="pressure22" class="actuator" tendon="actuator22" />
    <general name="pressure31" class="actuator" tendon="actuator31" />
    <general name="pressure32" class="actuator" tendon="actuator32" />
    <general name="support0_7" class="support" site="support0_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support0_8" class="support" site="support0_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support2_7" class="support" site="support2_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support2_8" class="support" site="support2_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support4_7" class="support" site="support4_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support4_8" class="support" site="support4_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support6_7" class="support" site="support6_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support6_8" class="support" site="support6_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support8_7" class="support" site="support8_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support8_8" class="support" site="support8_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support10_7" class="support" site="support10_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support10_8" class="support" site="support10_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support12_7" class="support" site="support12_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support12_8" class="support" site="support12_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support14_7" class="support" site="support14_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support14_8" class="support" site="support14_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support16_7" class="support" site="support16_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support16_8" class="support" site="support16_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support18_7" class="support" site="support18_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support18_8" class="support" site="support18_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support20_7" class="support" site="support20_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support20_8" class="support" site="support20_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support22_7" class="support" site="support22_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support22_8" class="support" site="support22_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support24_7" class="support" site="support24_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support24_8" class="support" site="support24_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support26_7" class="support" site="support26_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support26_8" class="support" site="support26_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support28_7" class="support" site="support28_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support28_8" class="support" site="support28_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -200 -2" />
    <general name="support30_7" class="support" site="support30_7" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -100 -1" />
    <general name="support30_8" class="support" site="support30_8" refsite="surface" gear="0 0 1 0 0 0" biasprm="0 -100 -1" />
  </actuator>
  <sensor>
    <tendonpos name="length11" tendon="actuator11" />
    <tendonpos name="length12" tendon="actuator12" />
    <tendonpos name="length21" tendon="actuator21" />
    <tendonpos name="length22" tendon="actuator22" />
    <tendonpos name="length31" tendon="actuator31" />
    <tendonpos name="length32" tendon="actuator32" />
  </sensor>
</mujoco>
