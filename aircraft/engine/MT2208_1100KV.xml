<?xml version="1.0"?>
<!--
  T-Motor MT2208-18 1100KV outrunner on a 3S pack, for JSBSim's <brushless_dc_motor>.
  No datasheet was found: Kv is the label value, Rm and I0 are scaled from the SunnySky
  X2208 (aircraft/SOURCES.md): Rm 0.16 ohm, I0 0.4 A at 10 V.
  maxvolts is the full-charge 3S voltage, a reference only: the model's power system
  (aircraft/wing15/Systems/power.xml) sets fcs/throttle-pos-norm = motor volts / maxvolts,
  the ESC's duty times the pack's loaded voltage, and keeps its own copy of maxvolts, Kv and
  Rm (the adapter checks that they match these). See docs/power.md.
-->
<brushless_dc_motor name="MT2208-18 1100KV">
  <maxvolts> 12.6 </maxvolts>
  <velocityconstant> 1100 </velocityconstant>
  <coilresistance> 0.16 </coilresistance>
  <noloadcurrent> 0.4 </noloadcurrent>
</brushless_dc_motor>
