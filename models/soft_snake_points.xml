<mujoco model="soft_snake_3x10_law_equality">
  <compiler angle="radian" autolimits="true" />
  <option timestep="0.00222222222222" integrator="Euler" gravity="0 0 -9.81" solver="CG">
    <flag island="disable" midphase="disable" />
  </option>
  <size memory="8M" nuserdata="4" />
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
      <site name="skin150" class="skin" pos="0.0125 0 0" />
      <site name="skin151" class="skin" pos="0.0101127124297 0.00734731565366 0" />
      <site name="skin152" class="skin" pos="0.00386271242969 0.0118882064537 0" />
      <site name="skin153" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
      <site name="skin154" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
      <site name="skin155" class="skin" pos="-0.0125 1.53080849893e-18 0" />
      <site name="skin156" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
      <site name="skin157" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
      <site name="skin158" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
      <site name="skin159" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
      <body name="link14" pos="0 0 -0.015">
        <joint name="hinge15" class="hinge_rev" />
        <joint name="slide15" class="slide_rev" />
        <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
        <geom name="capsule14" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
        <site name="act1_14" class="actuator_site" pos="0.0125 0 0" />
        <site name="act2_14" class="actuator_site" pos="-0.0125 0 0" />
        <site name="skin140" class="skin" pos="0.0125 0 2.6645352591e-17" />
        <site name="skin141" class="skin" pos="0.0101127124297 0.00734731565366 2.6645352591e-17" />
        <site name="skin142" class="skin" pos="0.00386271242969 0.0118882064537 2.6645352591e-17" />
        <site name="skin143" class="skin" pos="-0.00386271242969 0.0118882064537 2.6645352591e-17" />
        <site name="skin144" class="skin" pos="-0.0101127124297 0.00734731565366 2.6645352591e-17" />
        <site name="skin145" class="skin" pos="-0.0125 1.53080849893e-18 2.6645352591e-17" />
        <site name="skin146" class="skin" pos="-0.0101127124297 -0.00734731565366 2.6645352591e-17" />
        <site name="skin147" class="skin" pos="-0.00386271242969 -0.0118882064537 2.6645352591e-17" />
        <site name="skin148" class="skin" pos="0.00386271242969 -0.0118882064537 2.6645352591e-17" />
        <site name="skin149" class="skin" pos="0.0101127124297 -0.00734731565366 2.6645352591e-17" />
        <body name="link13" pos="0 0 -0.015">
          <joint name="hinge14" class="hinge_rev" />
          <joint name="slide14" class="slide_rev" />
          <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
          <geom name="capsule13" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
          <site name="act1_13" class="actuator_site" pos="0.0125 0 0" />
          <site name="act2_13" class="actuator_site" pos="-0.0125 0 0" />
          <site name="skin130" class="skin" pos="0.0125 0 0" />
          <site name="skin131" class="skin" pos="0.0101127124297 0.00734731565366 0" />
          <site name="skin132" class="skin" pos="0.00386271242969 0.0118882064537 0" />
          <site name="skin133" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
          <site name="skin134" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
          <site name="skin135" class="skin" pos="-0.0125 1.53080849893e-18 0" />
          <site name="skin136" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
          <site name="skin137" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
          <site name="skin138" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
          <site name="skin139" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
          <body name="link12" pos="0 0 -0.015">
            <joint name="hinge13" class="hinge_rev" />
            <joint name="slide13" class="slide_rev" />
            <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
            <geom name="capsule12" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
            <site name="act1_12" class="actuator_site" pos="0.0125 0 0" />
            <site name="act2_12" class="actuator_site" pos="-0.0125 0 0" />
            <site name="skin120" class="skin" pos="0.0125 0 2.6645352591e-17" />
            <site name="skin121" class="skin" pos="0.0101127124297 0.00734731565366 2.6645352591e-17" />
            <site name="skin122" class="skin" pos="0.00386271242969 0.0118882064537 2.6645352591e-17" />
            <site name="skin123" class="skin" pos="-0.00386271242969 0.0118882064537 2.6645352591e-17" />
            <site name="skin124" class="skin" pos="-0.0101127124297 0.00734731565366 2.6645352591e-17" />
            <site name="skin125" class="skin" pos="-0.0125 1.53080849893e-18 2.6645352591e-17" />
            <site name="skin126" class="skin" pos="-0.0101127124297 -0.00734731565366 2.6645352591e-17" />
            <site name="skin127" class="skin" pos="-0.00386271242969 -0.0118882064537 2.6645352591e-17" />
            <site name="skin128" class="skin" pos="0.00386271242969 -0.0118882064537 2.6645352591e-17" />
            <site name="skin129" class="skin" pos="0.0101127124297 -0.00734731565366 2.6645352591e-17" />
            <body name="link11" pos="0 0 -0.015">
              <joint name="hinge12" class="hinge_rev" />
              <joint name="slide12" class="slide_rev" />
              <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
              <geom name="capsule11" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
              <site name="act1_11" class="actuator_site" pos="0.0125 0 0" />
              <site name="act2_11" class="actuator_site" pos="-0.0125 0 0" />
              <site name="skin110" class="skin" pos="0.0125 0 0" />
              <site name="skin111" class="skin" pos="0.0101127124297 0.00734731565366 0" />
              <site name="skin112" class="skin" pos="0.00386271242969 0.0118882064537 0" />
              <site name="skin113" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
              <site name="skin114" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
              <site name="skin115" class="skin" pos="-0.0125 1.53080849893e-18 0" />
              <site name="skin116" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
              <site name="skin117" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
              <site name="skin118" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
              <site name="skin119" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
              <body name="link10" pos="0 0 -0.015">
                <joint name="hinge11" class="hinge_rev" />
                <joint name="slide11" class="slide_rev" />
                <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                <geom name="capsule10" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                <site name="act1_10" class="actuator_site" pos="0.0125 0 0" />
                <site name="act2_10" class="actuator_site" pos="-0.0125 0 0" />
                <site name="skin100" class="skin" pos="0.0125 0 0" />
                <site name="skin101" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                <site name="skin102" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                <site name="skin103" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                <site name="skin104" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                <site name="skin105" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                <site name="skin106" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                <site name="skin107" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                <site name="skin108" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                <site name="skin109" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                <body name="link9" pos="0 0 -0.015">
                  <joint name="hinge10" class="hinge_rev" />
                  <joint name="slide10" class="slide_rev" />
                  <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                  <geom name="capsule9" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                  <site name="act1_9" class="actuator_site" pos="0.0125 0 0" />
                  <site name="act2_9" class="actuator_site" pos="-0.0125 0 0" />
                  <site name="skin90" class="skin" pos="0.0125 0 0" />
                  <site name="skin91" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                  <site name="skin92" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                  <site name="skin93" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                  <site name="skin94" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                  <site name="skin95" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                  <site name="skin96" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                  <site name="skin97" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                  <site name="skin98" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                  <site name="skin99" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                  <body name="link8" pos="0 0 -0.015">
                    <joint name="hinge9" class="hinge_rev" />
                    <joint name="slide9" class="slide_rev" />
                    <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                    <geom name="capsule8" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                    <site name="act1_8" class="actuator_site" pos="0.0125 0 0" />
                    <site name="act2_8" class="actuator_site" pos="-0.0125 0 0" />
                    <site name="skin80" class="skin" pos="0.0125 0 0" />
                    <site name="skin81" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                    <site name="skin82" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                    <site name="skin83" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                    <site name="skin84" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                    <site name="skin85" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                    <site name="skin86" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                    <site name="skin87" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                    <site name="skin88" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                    <site name="skin89" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                    <body name="link7" pos="0 0 -0.015">
                      <joint name="hinge8" class="hinge_rev" />
                      <joint name="slide8" class="slide_rev" />
                      <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                      <geom name="capsule7" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                      <site name="act1_7" class="actuator_site" pos="0.0125 0 0" />
                      <site name="act2_7" class="actuator_site" pos="-0.0125 0 0" />
                      <site name="skin70" class="skin" pos="0.0125 0 1.33226762955e-17" />
                      <site name="skin71" class="skin" pos="0.0101127124297 0.00734731565366 1.33226762955e-17" />
                      <site name="skin72" class="skin" pos="0.00386271242969 0.0118882064537 1.33226762955e-17" />
                      <site name="skin73" class="skin" pos="-0.00386271242969 0.0118882064537 1.33226762955e-17" />
                      <site name="skin74" class="skin" pos="-0.0101127124297 0.00734731565366 1.33226762955e-17" />
                      <site name="skin75" class="skin" pos="-0.0125 1.53080849893e-18 1.33226762955e-17" />
                      <site name="skin76" class="skin" pos="-0.0101127124297 -0.00734731565366 1.33226762955e-17" />
                      <site name="skin77" class="skin" pos="-0.00386271242969 -0.0118882064537 1.33226762955e-17" />
                      <site name="skin78" class="skin" pos="0.00386271242969 -0.0118882064537 1.33226762955e-17" />
                      <site name="skin79" class="skin" pos="0.0101127124297 -0.00734731565366 1.33226762955e-17" />
                      <body name="link6" pos="0 0 -0.015">
                        <joint name="hinge7" class="hinge_rev" />
                        <joint name="slide7" class="slide_rev" />
                        <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                        <geom name="capsule6" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                        <site name="act1_6" class="actuator_site" pos="0.0125 0 0" />
                        <site name="act2_6" class="actuator_site" pos="-0.0125 0 0" />
                        <site name="skin60" class="skin" pos="0.0125 0 1.33226762955e-17" />
                        <site name="skin61" class="skin" pos="0.0101127124297 0.00734731565366 1.33226762955e-17" />
                        <site name="skin62" class="skin" pos="0.00386271242969 0.0118882064537 1.33226762955e-17" />
                        <site name="skin63" class="skin" pos="-0.00386271242969 0.0118882064537 1.33226762955e-17" />
                        <site name="skin64" class="skin" pos="-0.0101127124297 0.00734731565366 1.33226762955e-17" />
                        <site name="skin65" class="skin" pos="-0.0125 1.53080849893e-18 1.33226762955e-17" />
                        <site name="skin66" class="skin" pos="-0.0101127124297 -0.00734731565366 1.33226762955e-17" />
                        <site name="skin67" class="skin" pos="-0.00386271242969 -0.0118882064537 1.33226762955e-17" />
                        <site name="skin68" class="skin" pos="0.00386271242969 -0.0118882064537 1.33226762955e-17" />
                        <site name="skin69" class="skin" pos="0.0101127124297 -0.00734731565366 1.33226762955e-17" />
                        <body name="link5" pos="0 0 -0.015">
                          <joint name="hinge6" class="hinge_rev" />
                          <joint name="slide6" class="slide_rev" />
                          <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                          <geom name="capsule5" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                          <site name="act1_5" class="actuator_site" pos="0.0125 0 0" />
                          <site name="act2_5" class="actuator_site" pos="-0.0125 0 0" />
                          <site name="skin50" class="skin" pos="0.0125 0 0" />
                          <site name="skin51" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                          <site name="skin52" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                          <site name="skin53" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                          <site name="skin54" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                          <site name="skin55" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                          <site name="skin56" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                          <site name="skin57" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                          <site name="skin58" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                          <site name="skin59" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                          <body name="link4" pos="0 0 -0.015">
                            <joint name="hinge5" class="hinge_rev" />
                            <joint name="slide5" class="slide_rev" />
                            <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                            <geom name="capsule4" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                            <site name="act1_4" class="actuator_site" pos="0.0125 0 0" />
                            <site name="act2_4" class="actuator_site" pos="-0.0125 0 0" />
                            <site name="skin40" class="skin" pos="0.0125 0 0" />
                            <site name="skin41" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                            <site name="skin42" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                            <site name="skin43" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                            <site name="skin44" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                            <site name="skin45" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                            <site name="skin46" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                            <site name="skin47" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                            <site name="skin48" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                            <site name="skin49" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                            <body name="link3" pos="0 0 -0.015">
                              <joint name="hinge4" class="hinge_rev" />
                              <joint name="slide4" class="slide_rev" />
                              <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                              <geom name="capsule3" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                              <site name="act1_3" class="actuator_site" pos="0.0125 0 0" />
                              <site name="act2_3" class="actuator_site" pos="-0.0125 0 0" />
                              <site name="skin30" class="skin" pos="0.0125 0 6.66133814775e-18" />
                              <site name="skin31" class="skin" pos="0.0101127124297 0.00734731565366 6.66133814775e-18" />
                              <site name="skin32" class="skin" pos="0.00386271242969 0.0118882064537 6.66133814775e-18" />
                              <site name="skin33" class="skin" pos="-0.00386271242969 0.0118882064537 6.66133814775e-18" />
                              <site name="skin34" class="skin" pos="-0.0101127124297 0.00734731565366 6.66133814775e-18" />
                              <site name="skin35" class="skin" pos="-0.0125 1.53080849893e-18 6.66133814775e-18" />
                              <site name="skin36" class="skin" pos="-0.0101127124297 -0.00734731565366 6.66133814775e-18" />
                              <site name="skin37" class="skin" pos="-0.00386271242969 -0.0118882064537 6.66133814775e-18" />
                              <site name="skin38" class="skin" pos="0.00386271242969 -0.0118882064537 6.66133814775e-18" />
                              <site name="skin39" class="skin" pos="0.0101127124297 -0.00734731565366 6.66133814775e-18" />
                              <body name="link2" pos="0 0 -0.015">
                                <joint name="hinge3" class="hinge_rev" />
                                <joint name="slide3" class="slide_rev" />
                                <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                                <geom name="capsule2" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                                <site name="act1_2" class="actuator_site" pos="0.0125 0 0" />
                                <site name="act2_2" class="actuator_site" pos="-0.0125 0 0" />
                                <site name="skin20" class="skin" pos="0.0125 0 0" />
                                <site name="skin21" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                                <site name="skin22" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                                <site name="skin23" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                                <site name="skin24" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                                <site name="skin25" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                                <site name="skin26" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                                <site name="skin27" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                                <site name="skin28" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                                <site name="skin29" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                                <body name="link1" pos="0 0 -0.015">
                                  <joint name="hinge2" class="hinge_rev" />
                                  <joint name="slide2" class="slide_rev" />
                                  <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                                  <geom name="capsule1" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                                  <site name="act1_1" class="actuator_site" pos="0.0125 0 0" />
                                  <site name="act2_1" class="actuator_site" pos="-0.0125 0 0" />
                                  <site name="skin10" class="skin" pos="0.0125 0 0" />
                                  <site name="skin11" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                                  <site name="skin12" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                                  <site name="skin13" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                                  <site name="skin14" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                                  <site name="skin15" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                                  <site name="skin16" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                                  <site name="skin17" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                                  <site name="skin18" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                                  <site name="skin19" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                                  <body name="link0" pos="0 0 -0.015">
                                    <joint name="hinge1" class="hinge_rev" />
                                    <joint name="slide1" class="slide_rev" />
                                    <inertial pos="0 0 0.00375" mass="0.005" diaginertia="2.1875e-07 2.1875e-07 3.90625e-07" />
                                    <geom name="capsule0" class="link" fromto="0 0 0 0 0 0.0075" />
                                    <site name="act1_0" class="actuator_site" pos="0.0125 0 0" />
                                    <site name="act2_0" class="actuator_site" pos="-0.0125 0 0" />
                                    <site name="skin0" class="skin" pos="0.0125 0 0" />
                                    <site name="skin1" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                                    <site name="skin2" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                                    <site name="skin3" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                                    <site name="skin4" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                                    <site name="skin5" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                                    <site name="skin6" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                                    <site name="skin7" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                                    <site name="skin8" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                                    <site name="skin9" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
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
        <site name="skin160" class="skin" pos="0.0125 0 0" />
        <site name="skin161" class="skin" pos="0.0101127124297 0.00734731565366 0" />
        <site name="skin162" class="skin" pos="0.00386271242969 0.0118882064537 0" />
        <site name="skin163" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
        <site name="skin164" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
        <site name="skin165" class="skin" pos="-0.0125 1.53080849893e-18 0" />
        <site name="skin166" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
        <site name="skin167" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
        <site name="skin168" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
        <site name="skin169" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
        <body name="link17" pos="0 0 0.015">
          <joint name="slide17" class="slide" />
          <joint name="hinge17" class="hinge" />
          <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
          <geom name="capsule17" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
          <site name="act1_17" class="actuator_site" pos="0.0125 0 0" />
          <site name="act2_17" class="actuator_site" pos="-0.0125 0 0" />
          <site name="skin170" class="skin" pos="0.0125 0 0" />
          <site name="skin171" class="skin" pos="0.0101127124297 0.00734731565366 0" />
          <site name="skin172" class="skin" pos="0.00386271242969 0.0118882064537 0" />
          <site name="skin173" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
          <site name="skin174" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
          <site name="skin175" class="skin" pos="-0.0125 1.53080849893e-18 0" />
          <site name="skin176" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
          <site name="skin177" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
          <site name="skin178" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
          <site name="skin179" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
          <body name="link18" pos="0 0 0.015">
            <joint name="slide18" class="slide" />
            <joint name="hinge18" class="hinge" />
            <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
            <geom name="capsule18" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
            <site name="act1_18" class="actuator_site" pos="0.0125 0 0" />
            <site name="act2_18" class="actuator_site" pos="-0.0125 0 0" />
            <site name="skin180" class="skin" pos="0.0125 0 0" />
            <site name="skin181" class="skin" pos="0.0101127124297 0.00734731565366 0" />
            <site name="skin182" class="skin" pos="0.00386271242969 0.0118882064537 0" />
            <site name="skin183" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
            <site name="skin184" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
            <site name="skin185" class="skin" pos="-0.0125 1.53080849893e-18 0" />
            <site name="skin186" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
            <site name="skin187" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
            <site name="skin188" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
            <site name="skin189" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
            <body name="link19" pos="0 0 0.015">
              <joint name="slide19" class="slide" />
              <joint name="hinge19" class="hinge" />
              <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
              <geom name="capsule19" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
              <site name="act1_19" class="actuator_site" pos="0.0125 0 0" />
              <site name="act2_19" class="actuator_site" pos="-0.0125 0 0" />
              <site name="skin190" class="skin" pos="0.0125 0 0" />
              <site name="skin191" class="skin" pos="0.0101127124297 0.00734731565366 0" />
              <site name="skin192" class="skin" pos="0.00386271242969 0.0118882064537 0" />
              <site name="skin193" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
              <site name="skin194" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
              <site name="skin195" class="skin" pos="-0.0125 1.53080849893e-18 0" />
              <site name="skin196" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
              <site name="skin197" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
              <site name="skin198" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
              <site name="skin199" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
              <body name="link20" pos="0 0 0.015">
                <joint name="slide20" class="slide" />
                <joint name="hinge20" class="hinge" />
                <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                <geom name="capsule20" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                <site name="act1_20" class="actuator_site" pos="0.0125 0 0" />
                <site name="act2_20" class="actuator_site" pos="-0.0125 0 0" />
                <site name="skin200" class="skin" pos="0.0125 0 0" />
                <site name="skin201" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                <site name="skin202" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                <site name="skin203" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                <site name="skin204" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                <site name="skin205" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                <site name="skin206" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                <site name="skin207" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                <site name="skin208" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                <site name="skin209" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                <body name="link21" pos="0 0 0.015">
                  <joint name="slide21" class="slide" />
                  <joint name="hinge21" class="hinge" />
                  <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                  <geom name="capsule21" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                  <site name="act1_21" class="actuator_site" pos="0.0125 0 0" />
                  <site name="act2_21" class="actuator_site" pos="-0.0125 0 0" />
                  <site name="skin210" class="skin" pos="0.0125 0 0" />
                  <site name="skin211" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                  <site name="skin212" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                  <site name="skin213" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                  <site name="skin214" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                  <site name="skin215" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                  <site name="skin216" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                  <site name="skin217" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                  <site name="skin218" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                  <site name="skin219" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                  <body name="link22" pos="0 0 0.015">
                    <joint name="slide22" class="slide" />
                    <joint name="hinge22" class="hinge" />
                    <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                    <geom name="capsule22" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                    <site name="act1_22" class="actuator_site" pos="0.0125 0 0" />
                    <site name="act2_22" class="actuator_site" pos="-0.0125 0 0" />
                    <site name="skin220" class="skin" pos="0.0125 0 0" />
                    <site name="skin221" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                    <site name="skin222" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                    <site name="skin223" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                    <site name="skin224" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                    <site name="skin225" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                    <site name="skin226" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                    <site name="skin227" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                    <site name="skin228" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                    <site name="skin229" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                    <body name="link23" pos="0 0 0.015">
                      <joint name="slide23" class="slide" />
                      <joint name="hinge23" class="hinge" />
                      <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                      <geom name="capsule23" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                      <site name="act1_23" class="actuator_site" pos="0.0125 0 0" />
                      <site name="act2_23" class="actuator_site" pos="-0.0125 0 0" />
                      <site name="skin230" class="skin" pos="0.0125 0 5.3290705182e-17" />
                      <site name="skin231" class="skin" pos="0.0101127124297 0.00734731565366 5.3290705182e-17" />
                      <site name="skin232" class="skin" pos="0.00386271242969 0.0118882064537 5.3290705182e-17" />
                      <site name="skin233" class="skin" pos="-0.00386271242969 0.0118882064537 5.3290705182e-17" />
                      <site name="skin234" class="skin" pos="-0.0101127124297 0.00734731565366 5.3290705182e-17" />
                      <site name="skin235" class="skin" pos="-0.0125 1.53080849893e-18 5.3290705182e-17" />
                      <site name="skin236" class="skin" pos="-0.0101127124297 -0.00734731565366 5.3290705182e-17" />
                      <site name="skin237" class="skin" pos="-0.00386271242969 -0.0118882064537 5.3290705182e-17" />
                      <site name="skin238" class="skin" pos="0.00386271242969 -0.0118882064537 5.3290705182e-17" />
                      <site name="skin239" class="skin" pos="0.0101127124297 -0.00734731565366 5.3290705182e-17" />
                      <body name="link24" pos="0 0 0.015">
                        <joint name="slide24" class="slide" />
                        <joint name="hinge24" class="hinge" />
                        <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                        <geom name="capsule24" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                        <site name="act1_24" class="actuator_site" pos="0.0125 0 0" />
                        <site name="act2_24" class="actuator_site" pos="-0.0125 0 0" />
                        <site name="skin240" class="skin" pos="0.0125 0 5.3290705182e-17" />
                        <site name="skin241" class="skin" pos="0.0101127124297 0.00734731565366 5.3290705182e-17" />
                        <site name="skin242" class="skin" pos="0.00386271242969 0.0118882064537 5.3290705182e-17" />
                        <site name="skin243" class="skin" pos="-0.00386271242969 0.0118882064537 5.3290705182e-17" />
                        <site name="skin244" class="skin" pos="-0.0101127124297 0.00734731565366 5.3290705182e-17" />
                        <site name="skin245" class="skin" pos="-0.0125 1.53080849893e-18 5.3290705182e-17" />
                        <site name="skin246" class="skin" pos="-0.0101127124297 -0.00734731565366 5.3290705182e-17" />
                        <site name="skin247" class="skin" pos="-0.00386271242969 -0.0118882064537 5.3290705182e-17" />
                        <site name="skin248" class="skin" pos="0.00386271242969 -0.0118882064537 5.3290705182e-17" />
                        <site name="skin249" class="skin" pos="0.0101127124297 -0.00734731565366 5.3290705182e-17" />
                        <body name="link25" pos="0 0 0.015">
                          <joint name="slide25" class="slide" />
                          <joint name="hinge25" class="hinge" />
                          <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                          <geom name="capsule25" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                          <site name="act1_25" class="actuator_site" pos="0.0125 0 0" />
                          <site name="act2_25" class="actuator_site" pos="-0.0125 0 0" />
                          <site name="skin250" class="skin" pos="0.0125 0 0" />
                          <site name="skin251" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                          <site name="skin252" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                          <site name="skin253" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                          <site name="skin254" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                          <site name="skin255" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                          <site name="skin256" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                          <site name="skin257" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                          <site name="skin258" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                          <site name="skin259" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                          <body name="link26" pos="0 0 0.015">
                            <joint name="slide26" class="slide" />
                            <joint name="hinge26" class="hinge" />
                            <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                            <geom name="capsule26" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                            <site name="act1_26" class="actuator_site" pos="0.0125 0 0" />
                            <site name="act2_26" class="actuator_site" pos="-0.0125 0 0" />
                            <site name="skin260" class="skin" pos="0.0125 0 0" />
                            <site name="skin261" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                            <site name="skin262" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                            <site name="skin263" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                            <site name="skin264" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                            <site name="skin265" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                            <site name="skin266" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                            <site name="skin267" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                            <site name="skin268" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                            <site name="skin269" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                            <body name="link27" pos="0 0 0.015">
                              <joint name="slide27" class="slide" />
                              <joint name="hinge27" class="hinge" />
                              <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                              <geom name="capsule27" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                              <site name="act1_27" class="actuator_site" pos="0.0125 0 0" />
                              <site name="act2_27" class="actuator_site" pos="-0.0125 0 0" />
                              <site name="skin270" class="skin" pos="0.0125 0 0" />
                              <site name="skin271" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                              <site name="skin272" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                              <site name="skin273" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                              <site name="skin274" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                              <site name="skin275" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                              <site name="skin276" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                              <site name="skin277" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                              <site name="skin278" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                              <site name="skin279" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
                              <body name="link28" pos="0 0 0.015">
                                <joint name="slide28" class="slide" />
                                <joint name="hinge28" class="hinge" />
                                <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                                <geom name="capsule28" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                                <site name="act1_28" class="actuator_site" pos="0.0125 0 0" />
                                <site name="act2_28" class="actuator_site" pos="-0.0125 0 0" />
                                <site name="skin280" class="skin" pos="0.0125 0 5.3290705182e-17" />
                                <site name="skin281" class="skin" pos="0.0101127124297 0.00734731565366 5.3290705182e-17" />
                                <site name="skin282" class="skin" pos="0.00386271242969 0.0118882064537 5.3290705182e-17" />
                                <site name="skin283" class="skin" pos="-0.00386271242969 0.0118882064537 5.3290705182e-17" />
                                <site name="skin284" class="skin" pos="-0.0101127124297 0.00734731565366 5.3290705182e-17" />
                                <site name="skin285" class="skin" pos="-0.0125 1.53080849893e-18 5.3290705182e-17" />
                                <site name="skin286" class="skin" pos="-0.0101127124297 -0.00734731565366 5.3290705182e-17" />
                                <site name="skin287" class="skin" pos="-0.00386271242969 -0.0118882064537 5.3290705182e-17" />
                                <site name="skin288" class="skin" pos="0.00386271242969 -0.0118882064537 5.3290705182e-17" />
                                <site name="skin289" class="skin" pos="0.0101127124297 -0.00734731565366 5.3290705182e-17" />
                                <body name="link29" pos="0 0 0.015">
                                  <joint name="slide29" class="slide" />
                                  <joint name="hinge29" class="hinge" />
                                  <inertial pos="0 0 0" mass="0.01" diaginertia="5.78125e-07 5.78125e-07 7.8125e-07" />
                                  <geom name="capsule29" class="link" fromto="0 0 -0.0075 0 0 0.0075" />
                                  <site name="act1_29" class="actuator_site" pos="0.0125 0 0" />
                                  <site name="act2_29" class="actuator_site" pos="-0.0125 0 0" />
                                  <site name="skin290" class="skin" pos="0.0125 0 5.3290705182e-17" />
                                  <site name="skin291" class="skin" pos="0.0101127124297 0.00734731565366 5.3290705182e-17" />
                                  <site name="skin292" class="skin" pos="0.00386271242969 0.0118882064537 5.3290705182e-17" />
                                  <site name="skin293" class="skin" pos="-0.00386271242969 0.0118882064537 5.3290705182e-17" />
                                  <site name="skin294" class="skin" pos="-0.0101127124297 0.00734731565366 5.3290705182e-17" />
                                  <site name="skin295" class="skin" pos="-0.0125 1.53080849893e-18 5.3290705182e-17" />
                                  <site name="skin296" class="skin" pos="-0.0101127124297 -0.00734731565366 5.3290705182e-17" />
                                  <site name="skin297" class="skin" pos="-0.00386271242969 -0.0118882064537 5.3290705182e-17" />
                                  <site name="skin298" class="skin" pos="0.00386271242969 -0.0118882064537 5.3290705182e-17" />
                                  <site name="skin299" class="skin" pos="0.0101127124297 -0.00734731565366 5.3290705182e-17" />
                                  <body name="link30" pos="0 0 0.015">
                                    <joint name="slide30" class="slide" />
                                    <joint name="hinge30" class="hinge" />
                                    <inertial pos="0 0 -0.00375" mass="0.005" diaginertia="2.1875e-07 2.1875e-07 3.90625e-07" />
                                    <geom name="capsule30" class="link" fromto="0 0 -0.0075 0 0 0" />
                                    <site name="act1_30" class="actuator_site" pos="0.0125 0 0" />
                                    <site name="act2_30" class="actuator_site" pos="-0.0125 0 0" />
                                    <site name="skin300" class="skin" pos="0.0125 0 0" />
                                    <site name="skin301" class="skin" pos="0.0101127124297 0.00734731565366 0" />
                                    <site name="skin302" class="skin" pos="0.00386271242969 0.0118882064537 0" />
                                    <site name="skin303" class="skin" pos="-0.00386271242969 0.0118882064537 0" />
                                    <site name="skin304" class="skin" pos="-0.0101127124297 0.00734731565366 0" />
                                    <site name="skin305" class="skin" pos="-0.0125 1.53080849893e-18 0" />
                                    <site name="skin306" class="skin" pos="-0.0101127124297 -0.00734731565366 0" />
                                    <site name="skin307" class="skin" pos="-0.00386271242969 -0.0118882064537 0" />
                                    <site name="skin308" class="skin" pos="0.00386271242969 -0.0118882064537 0" />
                                    <site name="skin309" class="skin" pos="0.0101127124297 -0.00734731565366 0" />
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
  </worldbody>
  <custom>
    <numeric name="softsnake_law" size="424" data="731901270.0 1.0 0.0 1.0 31.0 31.0 10.0 0.0 0.0 3.0 10.0 0.9 1.0 38.0 69.0 99.0 129.0 159.0 189.0 219.0 250.0 312.0 343.0 374.0 384.0 394.0 400.0 404.0 415.0 424.0 424.0 424.0 424.0 424.0 424.0 424.0 424.0 281.0 16.0 15.0 14.0 13.0 12.0 11.0 10.0 9.0 8.0 7.0 6.0 5.0 4.0 3.0 2.0 1.0 17.0 18.0 19.0 20.0 21.0 22.0 23.0 24.0 25.0 26.0 27.0 28.0 29.0 30.0 31.0 29.0 27.0 25.0 23.0 21.0 19.0 17.0 15.0 13.0 11.0 9.0 7.0 5.0 3.0 1.0 32.0 34.0 36.0 38.0 40.0 42.0 44.0 46.0 48.0 50.0 52.0 54.0 56.0 58.0 60.0 35.0 33.0 31.0 29.0 27.0 25.0 23.0 21.0 19.0 17.0 15.0 13.0 11.0 9.0 7.0 38.0 40.0 42.0 44.0 46.0 48.0 50.0 52.0 54.0 56.0 58.0 60.0 62.0 64.0 66.0 36.0 34.0 32.0 30.0 28.0 26.0 24.0 22.0 20.0 18.0 16.0 14.0 12.0 10.0 8.0 37.0 39.0 41.0 43.0 45.0 47.0 49.0 51.0 53.0 55.0 57.0 59.0 61.0 63.0 65.0 35.0 33.0 31.0 29.0 27.0 25.0 23.0 21.0 19.0 17.0 15.0 13.0 11.0 9.0 7.0 36.0 38.0 40.0 42.0 44.0 46.0 48.0 50.0 52.0 54.0 56.0 58.0 60.0 62.0 64.0 34.0 32.0 30.0 28.0 26.0 24.0 22.0 20.0 18.0 16.0 14.0 12.0 10.0 8.0 6.0 37.0 39.0 41.0 43.0 45.0 47.0 49.0 51.0 53.0 55.0 57.0 59.0 61.0 63.0 65.0 200.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0 200.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 -1.0 15.0 16.0 17.0 18.0 19.0 20.0 21.0 22.0 23.0 24.0 25.0 26.0 27.0 28.0 29.0 0.0 1.0 2.0 3.0 4.0 5.0 6.0 7.0 8.0 9.0 10.0 11.0 12.0 13.0 14.0 15.0 16.0 17.0 18.0 19.0 20.0 21.0 22.0 23.0 24.0 25.0 26.0 27.0 28.0 29.0 29.0 0.0 0.0 0.0 4.440892098500626e-16 0.0 0.0 8.881784197001252e-16 8.881784197001252e-16 0.0 0.0 0.0 0.0 1.7763568394002505e-15 0.0 1.7763568394002505e-15 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 3.552713678800501e-15 3.552713678800501e-15 0.0 0.0 0.0 3.552713678800501e-15 3.552713678800501e-15 1.0 0.0125 0.010112712429686845 0.0038627124296868433 -0.003862712429686842 -0.010112712429686843 -0.0125 -0.010112712429686845 -0.0038627124296868446 0.0038627124296868407 0.010112712429686843 0.0 0.007347315653655914 0.01188820645368942 0.011888206453689421 0.007347315653655916 1.5308084989341916e-18 -0.007347315653655913 -0.01188820645368942 -0.011888206453689421 -0.007347315653655918 0.005875 0.009125 0.15 1.0 0.0125 0.1 0.05 100.0 1.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0" />
  </custom>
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
