<?xml version="1.0"?>
<!--
  Power system of wing15, inside the JSBSim model: a 3S NCR18650B pack (OCV table of SOC,
  R0 plus one RC pair, Coulomb counting, energy), the KISS 18A ESC (duty, efficiency that
  depends on the duty, a soft current and low-voltage limit, freewheeling or braking at low
  duty) and the avionics load. Sources and measured behaviour: docs/power.md; the Python
  reference model of the same equations is fdm/battery.py.

  Order. The flight-control systems run before the propulsion in a JSBSim frame. This channel
  solves the frame's circuit (pack EMF and R0, ESC duty and efficiency, the motor's back-EMF at
  the propeller speed JSBSim's motor will use, its coil resistance) for the pack voltage, sets
  the motor voltage through fcs/throttle-pos-norm = motor volts / <maxvolts> of the engine file
  (JSBSim's brushless_dc_motor runs from MaxVolts x throttle-pos-norm), so the motor then draws
  the current predicted here, and integrates the pack over the frame with that current.

  Inputs (read-write):
    fcs/throttle-cmd-norm            ESC duty command 0..1
    electrical/battery/drain         1 integrates the pack, 0 holds it (trim, settling)
    electrical/esc/brake             0 freewheel (default), 1 braking ESC (regenerates)
    electrical/avionics/power-w      avionics load drawn from the pack
    electrical/battery/*             pack state and pack-level parameters (3S1P defaults; the
                                     adapter rewrites them for another pack or start)
  Outputs: electrical/battery/{soc, voltage-v, current-a, energy-used-j, charge-used-c, emf-v,
    v-free-v}, electrical/esc/{duty, efficiency, limit}, electrical/motor/{volts, back-emf-v},
    fcs/throttle-pos-norm, contact/strike. The channel is kept to few components: it runs at
    every frame and costs about 1.2-1.6 us of a 5.5 us run() (docs/power.md).
-->
<system name="wing15 power: NCR18650B pack, KISS 18A ESC, avionics">

  <!-- Pack (pack-level values; these defaults are the 3S1P pack of NCR18650B cells, per cell
       3.2 Ah, R0 40 mOhm, R1 15 mOhm, C1 300 F: aircraft/README.md). The adapter writes them
       from fdm/battery.py BatteryParams for another pack; they are inputs, not derived here,
       because this channel runs at every frame. -->
  <property value="3"> electrical/battery/series </property>
  <property value="11520"> electrical/battery/capacity-c </property>
  <property value="0.12"> electrical/battery/r0-ohm </property>
  <property value="0.045"> electrical/battery/r1-ohm </property>
  <!-- tau = R1 C1 of a cell (the series/parallel scaling cancels) -->
  <property value="4.5"> electrical/battery/tau-s </property>
  <!-- Soft limits: the pack current (the lower of the cells' rating, datasheet maximum
       continuous discharge 2C = 6.7 A a cell, and the ESC's, KISS 18A) and the loaded voltage
       below which the ESC reduces its duty (3.0 V a cell, the former hard cut-off). -->
  <property value="6.7"> electrical/battery/max-current-a </property>
  <property value="9.0"> electrical/battery/min-v </property>
  <!-- Integral gain of the limiter: 1/s per unit of relative violation. -->
  <property value="5.0"> electrical/esc/limit-gain </property>
  <!-- Motor constants the ESC's circuit needs: those of the engine file (the adapter checks). -->
  <property value="12.6"> electrical/motor/max-volts </property>
  <property value="1100"> electrical/motor/kv-rpm-per-v </property>
  <property value="0.16"> electrical/motor/coil-resistance-ohm </property>

  <property value="3.0"> electrical/avionics/power-w </property>
  <property value="0"> electrical/esc/brake </property>
  <property value="1"> electrical/battery/drain </property>

  <!-- State (initial values: a full pack at rest). -->
  <property value="1.0"> electrical/battery/soc </property>
  <property value="0.0"> electrical/battery/v-rc-v </property>
  <property value="0.0"> electrical/battery/energy-used-j </property>
  <property value="0.0"> electrical/battery/charge-used-c </property>
  <property value="1.0"> electrical/esc/limit </property>

  <channel name="pack and ESC">
    <!-- Applied duty: the command times the soft limit (last frame's); none once the pack is empty. -->
    <fcs_function name="electrical/esc/duty">
      <function>
        <product>
          <max> <value> 0 </value> <min> <value> 1 </value> <property> fcs/throttle-cmd-norm </property> </min> </max>
          <property> electrical/esc/limit </property>
          <gt> <property> electrical/battery/soc </property> <value> 0 </value> </gt>
        </product>
      </function>
    </fcs_function>

    <!-- ESC efficiency (output / input power) versus duty: the switching losses weigh most at
         low duty and vanish at full duty (shape: Gong and Verstraete, "Experimental testing of
         electronic speed controllers for UAVs", AIAA 2017-4955; the values are an estimate for
         the KISS 18A, 0.90 near the cruise duty like the former constant). Same table:
         fdm/battery.py ESC_EFFICIENCY. -->
    <fcs_function name="electrical/esc/efficiency">
      <function>
        <table>
          <independentVar lookup="row"> electrical/esc/duty </independentVar>
          <tableData>
            0.00  0.60
            0.10  0.70
            0.20  0.80
            0.30  0.86
            0.40  0.89
            0.50  0.91
            0.60  0.925
            0.70  0.935
            0.80  0.945
            0.90  0.955
            1.00  0.97
          </tableData>
        </table>
      </function>
    </fcs_function>

    <!-- E = OCV(SOC) - v_RC, the source behind R0. Open-circuit voltage per cell versus SOC
         (NCA-typical estimate, aircraft/README.md) times the series count. Same table:
         fdm/battery.py NCR18650B_OCV_V. -->
    <fcs_function name="electrical/battery/emf-v">
      <function>
        <difference>
          <product>
            <property> electrical/battery/series </property>
            <table>
              <independentVar lookup="row"> electrical/battery/soc </independentVar>
              <tableData>
                0.00  2.50
                0.02  3.00
                0.05  3.17
                0.10  3.30
                0.20  3.44
                0.30  3.53
                0.40  3.61
                0.50  3.69
                0.60  3.79
                0.70  3.88
                0.80  3.97
                0.90  4.07
                1.00  4.18
              </tableData>
            </table>
          </product>
          <property> electrical/battery/v-rc-v </property>
        </difference>
      </function>
    </fcs_function>
    <!-- Back-EMF b at the propeller speed JSBSim's motor uses in this frame (its last). -->
    <fcs_function name="electrical/motor/back-emf-v">
      <function>
        <quotient> <property> propulsion/engine/propeller-rpm </property> <property> electrical/motor/kv-rpm-per-v </property> </quotient>
      </function>
    </fcs_function>

    <!-- The frame's circuit, solved for the pack's terminal voltage V. Motor current
         I_m = (d V - b) / Rm (JSBSim's brushless model), pack current I = k d I_m + P_av / V
         with k = 1/eta driving and k = eta braking; V = E - R0 I gives
         (1 + g) V^2 - (E + h) V + R0 P_av = 0 with g = k R0 d^2 / Rm, h = k R0 d b / Rm: V is the
         larger root. With I_m = 0 (freewheeling, or no load) it is V^2 - E V + R0 P_av = 0, whose
         root V0 also decides the regime: the motor draws (I_m >= 0 at the solution) exactly when
         d V0 >= b. All roots agree where d V0 = b: the switch between them is continuous. -->
    <fcs_function name="electrical/battery/v-free-v">
      <function>
        <product> <value> 0.5 </value>
          <sum> <property> electrical/battery/emf-v </property>
            <pow> <max> <value> 0 </value> <difference> <pow> <property> electrical/battery/emf-v </property> <value> 2 </value> </pow> <product> <value> 4 </value> <property> electrical/battery/r0-ohm </property> <property> electrical/avionics/power-w </property> </product> </difference> </max> <value> 0.5 </value> </pow>
          </sum>
        </product>
      </function>
    </fcs_function>
    <fcs_function name="electrical/battery/voltage-v">
      <function>
        <ifthen>
          <ge> <product> <property> electrical/esc/duty </property> <property> electrical/battery/v-free-v </property> </product> <property> electrical/motor/back-emf-v </property> </ge>
          <quotient>
            <sum> <property> electrical/battery/emf-v </property> <quotient> <product> <quotient> <value> 1 </value> <property> electrical/esc/efficiency </property> </quotient> <property> electrical/battery/r0-ohm </property> <property> electrical/esc/duty </property> <property> electrical/motor/back-emf-v </property> </product> <property> electrical/motor/coil-resistance-ohm </property> </quotient>
              <pow> <max> <value> 0 </value> <difference>
                <pow> <sum> <property> electrical/battery/emf-v </property> <quotient> <product> <quotient> <value> 1 </value> <property> electrical/esc/efficiency </property> </quotient> <property> electrical/battery/r0-ohm </property> <property> electrical/esc/duty </property> <property> electrical/motor/back-emf-v </property> </product> <property> electrical/motor/coil-resistance-ohm </property> </quotient> </sum> <value> 2 </value> </pow>
                <product> <value> 4 </value> <property> electrical/battery/r0-ohm </property> <property> electrical/avionics/power-w </property> <sum> <value> 1 </value> <quotient> <product> <quotient> <value> 1 </value> <property> electrical/esc/efficiency </property> </quotient> <property> electrical/battery/r0-ohm </property> <property> electrical/esc/duty </property> <property> electrical/esc/duty </property> </product> <property> electrical/motor/coil-resistance-ohm </property> </quotient> </sum> </product>
              </difference> </max> <value> 0.5 </value> </pow>
            </sum>
            <product> <value> 2 </value> <sum> <value> 1 </value> <quotient> <product> <quotient> <value> 1 </value> <property> electrical/esc/efficiency </property> </quotient> <property> electrical/battery/r0-ohm </property> <property> electrical/esc/duty </property> <property> electrical/esc/duty </property> </product> <property> electrical/motor/coil-resistance-ohm </property> </quotient> </sum> </product>
          </quotient>
          <ifthen> <gt> <property> electrical/esc/brake </property> <value> 0.5 </value> </gt>
            <quotient>
              <sum> <property> electrical/battery/emf-v </property> <quotient> <product> <property> electrical/esc/efficiency </property> <property> electrical/battery/r0-ohm </property> <property> electrical/esc/duty </property> <property> electrical/motor/back-emf-v </property> </product> <property> electrical/motor/coil-resistance-ohm </property> </quotient>
                <pow> <max> <value> 0 </value> <difference>
                  <pow> <sum> <property> electrical/battery/emf-v </property> <quotient> <product> <property> electrical/esc/efficiency </property> <property> electrical/battery/r0-ohm </property> <property> electrical/esc/duty </property> <property> electrical/motor/back-emf-v </property> </product> <property> electrical/motor/coil-resistance-ohm </property> </quotient> </sum> <value> 2 </value> </pow>
                  <product> <value> 4 </value> <property> electrical/battery/r0-ohm </property> <property> electrical/avionics/power-w </property> <sum> <value> 1 </value> <quotient> <product> <property> electrical/esc/efficiency </property> <property> electrical/battery/r0-ohm </property> <property> electrical/esc/duty </property> <property> electrical/esc/duty </property> </product> <property> electrical/motor/coil-resistance-ohm </property> </quotient> </sum> </product>
                </difference> </max> <value> 0.5 </value> </pow>
              </sum>
              <product> <value> 2 </value> <sum> <value> 1 </value> <quotient> <product> <property> electrical/esc/efficiency </property> <property> electrical/battery/r0-ohm </property> <property> electrical/esc/duty </property> <property> electrical/esc/duty </property> </product> <property> electrical/motor/coil-resistance-ohm </property> </quotient> </sum> </product>
            </quotient>
            <property> electrical/battery/v-free-v </property>
          </ifthen>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="electrical/battery/current-a">
      <function>
        <quotient> <difference> <property> electrical/battery/emf-v </property> <property> electrical/battery/voltage-v </property> </difference> <property> electrical/battery/r0-ohm </property> </quotient>
      </function>
    </fcs_function>

    <!-- Motor voltage: duty x pack voltage. A freewheeling ESC (brake 0) never holds the motor
         below its back-EMF, so the motor current never reverses: the propeller windmills against
         the motor's friction (JSBSim 1.3's brushless model gives the torque (I - I0)/Kv, so
         -I0/Kv at I = 0) instead of being short-circuit braked. JSBSim's motor runs from
         <maxvolts> x fcs/throttle-pos-norm. -->
    <fcs_function name="electrical/motor/volts">
      <function>
        <ifthen> <gt> <property> electrical/esc/brake </property> <value> 0.5 </value> </gt>
          <product> <property> electrical/esc/duty </property> <property> electrical/battery/voltage-v </property> </product>
          <max> <product> <property> electrical/esc/duty </property> <property> electrical/battery/voltage-v </property> </product> <property> electrical/motor/back-emf-v </property> </max>
        </ifthen>
      </function>
    </fcs_function>
    <fcs_function name="electrical/motor/throttle-norm">
      <function>
        <quotient> <property> electrical/motor/volts </property> <property> electrical/motor/max-volts </property> </quotient>
      </function>
      <output> fcs/throttle-pos-norm </output>
    </fcs_function>

    <!-- Integration step: the frame's dt while the pack drains, 0 while it is held. -->
    <fcs_function name="electrical/battery/dt-s">
      <function>
        <product> <property> simulation/dt </property> <property> electrical/battery/drain </property> </product>
      </function>
    </fcs_function>
    <!-- Energy, charge and SOC: the frame's current held over the frame. -->
    <fcs_function name="electrical/battery/energy-used-j">
      <function>
        <sum> <property> electrical/battery/energy-used-j </property> <product> <property> electrical/battery/dt-s </property> <property> electrical/battery/current-a </property> <property> electrical/battery/voltage-v </property> </product> </sum>
      </function>
    </fcs_function>
    <fcs_function name="electrical/battery/charge-used-c">
      <function>
        <sum> <property> electrical/battery/charge-used-c </property> <product> <property> electrical/battery/dt-s </property> <property> electrical/battery/current-a </property> </product> </sum>
      </function>
    </fcs_function>
    <fcs_function name="electrical/battery/soc">
      <function>
        <max> <value> 0 </value> <min> <value> 1 </value>
          <difference> <property> electrical/battery/soc </property>
            <quotient> <product> <property> electrical/battery/dt-s </property> <property> electrical/battery/current-a </property> </product>
              <property> electrical/battery/capacity-c </property> </quotient>
          </difference>
        </min> </max>
      </function>
    </fcs_function>
    <!-- RC pair, exact for a current held over the frame: v += (I R1 - v)(1 - exp(-dt / (R1 C1))). -->
    <fcs_function name="electrical/battery/v-rc-v">
      <function>
        <sum> <property> electrical/battery/v-rc-v </property>
          <product>
            <difference> <product> <property> electrical/battery/current-a </property> <property> electrical/battery/r1-ohm </property> </product> <property> electrical/battery/v-rc-v </property> </difference>
            <difference> <value> 1 </value> <exp> <quotient> <product> <value> -1 </value> <property> electrical/battery/dt-s </property> </product> <property> electrical/battery/tau-s </property> </quotient> </exp> </difference>
          </product>
        </sum>
      </function>
    </fcs_function>

    <!-- Soft limit: an integral loop on the worse of two relative margins (the pack current
         under its limit, the loaded voltage over its floor)
         scales the commanded duty down from the next frame on, and lets it recover once both
         margins are positive. Nothing latches. Held with the pack (dt-s = 0). -->
    <fcs_function name="electrical/esc/limit">
      <function>
        <max> <value> 0 </value> <min> <value> 1 </value>
          <sum> <property> electrical/esc/limit </property>
            <product> <property> electrical/battery/dt-s </property> <property> electrical/esc/limit-gain </property>
              <min>
                <difference> <value> 1 </value> <quotient> <property> electrical/battery/current-a </property> <property> electrical/battery/max-current-a </property> </quotient> </difference>
                <difference> <quotient> <property> electrical/battery/voltage-v </property> <property> electrical/battery/min-v </property> </quotient> <value> 1 </value> </difference>
              </min>
            </product>
          </sum>
        </min> </max>
      </function>
    </fcs_function>
  </channel>

  <channel name="ground strike">
    <!-- Latched: 1 once any contact point has touched the ground (the adapter clears it). -->
    <fcs_function name="contact/strike">
      <function>
        <max>
          <property> contact/strike </property>
          <property> contact/unit[0]/WOW </property>
          <property> contact/unit[1]/WOW </property>
          <property> contact/unit[2]/WOW </property>
          <property> contact/unit[3]/WOW </property>
        </max>
      </function>
    </fcs_function>
  </channel>
</system>
