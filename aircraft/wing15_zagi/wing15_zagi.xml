<?xml version="1.0"?>
<!--
  wing15: the 1.5 m span flying wing of the IMAV 2017 paper (SAVOX SH-0257MG elevons,
  T-Motor MT2208-18 1100KV pusher, APC 8x6E, 3S NCR18650B pack).
  Every number is sourced in aircraft/README.md. Structural frame: x aft from the root
  leading edge, y right, z up. Aerodynamic coefficients: Zagi flying wing (Beard & McLain,
  Small Unmanned Aircraft, app. E), non-dimensional, carried over; drag built up for this
  airframe; stall shaped for a reflexed flying wing (CLmax about 0.78); winglet terms added
  to CY_beta, CY_r, Cl_beta, Cn_beta, Cn_r (the Zagi set is finless: Cn_beta 0.0004).
  Elevon convention (commands and positions): positive = trailing edge UP, so
  left = elevator - aileron, right = elevator + aileron with elevator > 0 pitching up and
  aileron > 0 rolling right.
-->
<fdm_config name="wing15_zagi" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">

  <fileheader>
    <author> dcfsim </author>
    <description> 1.5 m flying wing, IMAV 2017 circular formation paper </description>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 0.33 </wingarea>
    <wingspan unit="M"> 1.5 </wingspan>
    <chord unit="M"> 0.228 </chord>
    <htailarea unit="M2"> 0 </htailarea>
    <htailarm unit="M"> 0 </htailarm>
    <vtailarea unit="M2"> 0 </vtailarea>
    <vtailarm unit="M"> 0 </vtailarm>
    <location name="AERORP" unit="M"> <x> 0.176 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0.05 </x> <y> 0 </y> <z> 0.02 </z> </location>
    <location name="VRP" unit="M"> <x> 0.176 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>

  <mass_balance>
    <!-- 3S1P aircraft, pack included (component build-up, README). -->
    <ixx unit="KG*M2"> 0.0835 </ixx>
    <iyy unit="KG*M2"> 0.0325 </iyy>
    <izz unit="KG*M2"> 0.116 </izz>
    <ixz unit="KG*M2"> 0 </ixz>
    <emptywt unit="KG"> 0.799 </emptywt>
    <location name="CG" unit="M"> <x> 0.176 </x> <y> 0 </y> <z> 0 </z> </location>
    <!-- The second 3-cell string of the 3S2P pack: 0 kg for 3S1P, set at run time
         through inertia/pointmass-weight-lbs[0]. Placed on the CG (the builder balances it). -->
    <pointmass name="second_string">
      <weight unit="KG"> 0.0 </weight>
      <location unit="M"> <x> 0.176 </x> <y> 0 </y> <z> 0 </z> </location>
    </pointmass>
  </mass_balance>

  <ground_reactions>
    <!-- Skid points only: they exist so that a ground strike is detected (WOW). -->
    <contact type="STRUCTURE" name="NOSE">
      <location unit="M"> <x> -0.20 </x> <y> 0 </y> <z> -0.03 </z> </location>
      <static_friction> 0.5 </static_friction>
      <dynamic_friction> 0.4 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 41 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 1.0 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="TAIL">
      <location unit="M"> <x> 0.30 </x> <y> 0 </y> <z> -0.02 </z> </location>
      <static_friction> 0.5 </static_friction>
      <dynamic_friction> 0.4 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 41 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 1.0 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="LEFT_TIP">
      <location unit="M"> <x> 0.42 </x> <y> -0.75 </y> <z> 0 </z> </location>
      <static_friction> 0.5 </static_friction>
      <dynamic_friction> 0.4 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 41 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 1.0 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="RIGHT_TIP">
      <location unit="M"> <x> 0.42 </x> <y> 0.75 </y> <z> 0 </z> </location>
      <static_friction> 0.5 </static_friction>
      <dynamic_friction> 0.4 </dynamic_friction>
      <spring_coeff unit="LBS/FT"> 41 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 1.0 </damping_coeff>
    </contact>
  </ground_reactions>

  <propulsion>
    <engine file="MT2208_1100KV">
      <thruster file="APC_8x6E">
        <location unit="M"> <x> 0.34 </x> <y> 0 </y> <z> 0 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
        <sense> -1 </sense>
        <p_factor> 0 </p_factor>
      </thruster>
    </engine>
  </propulsion>

  <!-- Pack, ESC, avionics load and the latched ground-strike flag (docs/power.md). -->
  <system file="../wing15/Systems/power"/>

  <flight_control name="wing15 elevon servos">
    <!-- Inputs written by fdm/jsbsim_wing.py: fcs/elevon-left-cmd-norm and
         fcs/elevon-right-cmd-norm in -1..1 (positive = trailing edge up).
         Servo: SAVOX SH-0257MG, first-order lag 0.03 s and 400 deg/s loaded rate limit. -->
    <property value="0"> fcs/elevon-left-cmd-norm </property>
    <property value="0"> fcs/elevon-right-cmd-norm </property>
    <property value="0.4363"> fcs/elevon-max-rad </property>
    <channel name="elevons">
      <pure_gain name="fcs/elevon-left-cmd-rad">
        <input> fcs/elevon-left-cmd-norm </input>
        <gain> fcs/elevon-max-rad </gain>
        <clipto> <min> -0.4363 </min> <max> 0.4363 </max> </clipto>
      </pure_gain>
      <actuator name="fcs/elevon-left-servo">
        <input> fcs/elevon-left-cmd-rad </input>
        <lag> 33.3 </lag>
        <rate_limit> 6.98 </rate_limit>
        <clipto> <min> -0.4363 </min> <max> 0.4363 </max> </clipto>
        <output> fcs/elevon-left-pos-rad </output>
      </actuator>
      <pure_gain name="fcs/elevon-right-cmd-rad">
        <input> fcs/elevon-right-cmd-norm </input>
        <gain> fcs/elevon-max-rad </gain>
        <clipto> <min> -0.4363 </min> <max> 0.4363 </max> </clipto>
      </pure_gain>
      <actuator name="fcs/elevon-right-servo">
        <input> fcs/elevon-right-cmd-rad </input>
        <lag> 33.3 </lag>
        <rate_limit> 6.98 </rate_limit>
        <clipto> <min> -0.4363 </min> <max> 0.4363 </max> </clipto>
        <output> fcs/elevon-right-pos-rad </output>
      </actuator>
    </channel>
  </flight_control>

  <aerodynamics>
    <!-- Elevon positions (trailing edge up positive) to the Beard & McLain deflections:
         de > 0 trailing edge down (nose down), da > 0 rolls right. -->
    <function name="aero/de-rad">
      <product>
        <value> -0.5 </value>
        <sum> <property> fcs/elevon-left-pos-rad </property> <property> fcs/elevon-right-pos-rad </property> </sum>
      </product>
    </function>
    <function name="aero/da-rad">
      <product>
        <value> 0.5 </value>
        <difference> <property> fcs/elevon-right-pos-rad </property> <property> fcs/elevon-left-pos-rad </property> </difference>
      </product>
    </function>
    <!-- Zagi CL0 + CL_alpha alpha (0.09167 + 3.5016 alpha) up to 8 deg, rounded to
         CLmax 0.78 at 13 deg, then a soft drop to a flat-plate-like plateau. -->
    <function name="aero/cl-alpha">
      <table>
        <independentVar lookup="row"> aero/alpha-deg </independentVar>
        <tableData>
          -90   0.00
          -45  -0.70
          -25  -0.55
          -14  -0.62
          -11  -0.56
           -8  -0.397
            0   0.0917
            8   0.5806
           10   0.680
           12   0.760
           13   0.780
           15   0.740
           18   0.640
           25   0.600
           45   0.700
           90   0.00
        </tableData>
      </table>
    </function>
    <function name="aero/cl-static">
      <sum>
        <property> aero/cl-alpha </property>
        <product> <value> 0.2724 </value> <property> aero/de-rad </property> </product>
      </sum>
    </function>

    <axis name="LIFT">
      <function name="aero/force/lift">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <property> aero/cl-static </property>
            <product> <value> 2.8932 </value> <property> aero/ci2vel </property> <property> velocities/q-aero-rad_sec </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <!-- CD0 0.037 built up for this airframe (README); induced 1/(pi e AR) with e 0.75,
           AR 6.82; elevon deflection drag 0.06 per rad^2; post-stall increment. -->
      <function name="aero/force/drag">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <value> 0.037 </value>
            <product> <value> 0.06224 </value> <property> aero/cl-static </property> <property> aero/cl-static </property> </product>
            <product> <value> 0.06 </value> <property> aero/de-rad </property> <property> aero/de-rad </property> </product>
            <product> <value> 0.06 </value> <property> aero/da-rad </property> <property> aero/da-rad </property> </product>
            <table>
              <independentVar lookup="row"> aero/alpha-deg </independentVar>
              <tableData>
                -90  1.10
                -45  0.55
                -20  0.12
                -14  0.02
                -11  0.00
                 12  0.00
                 15  0.04
                 20  0.13
                 30  0.30
                 45  0.55
                 90  1.10
              </tableData>
            </table>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="SIDE">
      <function name="aero/force/side">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <product> <value> -0.256 </value> <property> aero/beta-rad </property> </product>
            <product> <value> 0.051 </value> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="ROLL">
      <function name="aero/moment/roll">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <sum>
            <product> <value> -0.0358 </value> <property> aero/beta-rad </property> </product>
            <product> <value> -0.3209 </value> <property> aero/bi2vel </property> <property> velocities/p-aero-rad_sec </property> </product>
            <product> <value> 0.03066 </value> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property> </product>
            <product> <value> 0.1682 </value> <property> aero/da-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="PITCH">
      <function name="aero/moment/pitch">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/cbarw-ft </property>
          <sum>
            <value> -0.02338 </value>
            <product> <value> -0.5675 </value> <property> aero/alpha-rad </property> </product>
            <product> <value> -1.3990 </value> <property> aero/ci2vel </property> <property> velocities/q-aero-rad_sec </property> </product>
            <product> <value> -0.3254 </value> <property> aero/de-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="YAW">
      <function name="aero/moment/yaw">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <property> metrics/bw-ft </property>
          <sum>
            <product> <value> 0.0259 </value> <property> aero/beta-rad </property> </product>
            <product> <value> -0.01297 </value> <property> aero/bi2vel </property> <property> velocities/p-aero-rad_sec </property> </product>
            <product> <value> -0.0115 </value> <property> aero/bi2vel </property> <property> velocities/r-aero-rad_sec </property> </product>
            <product> <value> -0.00328 </value> <property> aero/da-rad </property> </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>

</fdm_config>
