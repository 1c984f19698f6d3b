<?xml version="1.0"?>
<!--
  FAMILY MEMBER wing15_elsmall (small elevons) written by aircraft/derive_wing15.py from aircraft/wing15/wing15.xml: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 15% chord from 0.22 m, 0.799 kg (3S1P), margin 7%.
  wing15_derived: the 1.5 m span flying wing of the IMAV 2017 paper (SAVOX SH-0257MG elevons,
  T-Motor MT2208-18 1100KV pusher, APC 8x6E, 3S NCR18650B pack).
  Every number is sourced in aircraft/README.md. Structural frame: x aft from the root
  leading edge, y right, z up. Aerodynamics: aero.xml, derived from this wing's geometry by
  aircraft/derive_wing15.py (AeroSandbox vortex lattice + NeuralFoil MH 45 build-up); the CG
  sits 7 % of the MAC ahead of the derived neutral point (the pack placed to put it there).
  Everything else (structure, power system, flight control) is the default wing15's: the engine and
  propeller come from aircraft/engine, the power <system> is aircraft/wing15/Systems/power.xml.
  Elevon convention (commands and positions): positive = trailing edge UP, so
  left = elevator - aileron, right = elevator + aileron with elevator > 0 pitching up and
  aileron > 0 rolling right.
-->
<fdm_config name="wing15_elsmall" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">

  <fileheader>
    <author> dcfsim </author>
    <description> 1.5 m flying wing, IMAV 2017 circular formation paper </description>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 0.33 </wingarea>
    <wingspan unit="M"> 1.5 </wingspan>
    <chord unit="M"> 0.2281 </chord>
    <htailarea unit="M2"> 0 </htailarea>
    <htailarm unit="M"> 0 </htailarm>
    <vtailarea unit="M2"> 0 </vtailarea>
    <vtailarm unit="M"> 0 </vtailarm>
    <location name="AERORP" unit="M"> <x> 0.2024 </x> <y> 0 </y> <z> 0 </z> </location>
    <location name="EYEPOINT" unit="M"> <x> 0.05 </x> <y> 0 </y> <z> 0.02 </z> </location>
    <location name="VRP" unit="M"> <x> 0.2024 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>

  <mass_balance>
    <!-- 3S1P aircraft, pack included (component build-up, README; pack at x -0.0519 m). -->
    <ixx unit="KG*M2"> 0.0835 </ixx>
    <iyy unit="KG*M2"> 0.0194 </iyy>
    <izz unit="KG*M2"> 0.1029 </izz>
    <ixz unit="KG*M2"> 0 </ixz>
    <emptywt unit="KG"> 0.799 </emptywt>
    <location name="CG" unit="M"> <x> 0.2024 </x> <y> 0 </y> <z> 0 </z> </location>
    <!-- The second 3-cell string of the 3S2P pack: 0 kg for 3S1P, set at run time
         through inertia/pointmass-weight-lbs[0]. Placed on the CG (the builder balances it). -->
    <pointmass name="second_string">
      <weight unit="KG"> 0.0 </weight>
      <location unit="M"> <x> 0.2024 </x> <y> 0 </y> <z> 0 </z> </location>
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

  <!-- Written by aircraft/derive_wing15.py from the geometry (AeroSandbox); do not edit by hand. -->
  <aerodynamics file="aero"/>

</fdm_config>
