<?xml version="1.0"?>
<!--
  APC 8x6E (thin electric) fixed-pitch propeller, 2 blades, 8 in diameter.
  C_THRUST / C_POWER versus advance ratio J = V/(n D): UIUC propeller database,
  APC 8x6E, runs at 5000-6700 rpm pooled (as tabulated in
  aircraft/SOURCES.md). UIUC, not APC's own PER3 data: APC overstates
  static CT by about 25 %. Beyond J = 0.95 (the last UIUC point, already just past zero
  thrust) the table continues with the slopes of its last measured segment (J 0.90-0.95:
  dCT/dJ -0.20, dCP/dJ -0.15): an extrapolation, not data. It is what the windmilling
  propeller flies on: CP = 0 near J = 1.06, and a freewheeling propeller (the ESC does not
  brake, power.xml) settles a little beyond it, where the air's torque balances the motor's
  friction, with CT about -0.03 (windmill drag about 0.1 N at 11 m/s; docs/power.md).
  Inertia: 4.8e-5 kg m^2 (estimate for the 13.9 g blade about its axis).
-->
<propeller name="APC 8x6E">
  <ixx unit="KG*M2"> 4.8e-05 </ixx>
  <diameter unit="IN"> 8 </diameter>
  <numblades> 2 </numblades>
  <gearratio> 1 </gearratio>
  <constspeed> 0 </constspeed>

  <table name="C_THRUST" type="internal">
    <tableData>
      0.00   0.1160
      0.10   0.1167
      0.20   0.1154
      0.30   0.1079
      0.40   0.0995
      0.50   0.0901
      0.55   0.0794
      0.60   0.0647
      0.65   0.0550
      0.70   0.0450
      0.75   0.0387
      0.80   0.0301
      0.85   0.0187
      0.90   0.0092
      0.95  -0.0009
      1.10  -0.0310
      1.50  -0.1100
    </tableData>
  </table>

  <table name="C_POWER" type="internal">
    <tableData>
      0.00   0.0755
      0.10   0.0740
      0.20   0.0706
      0.30   0.0703
      0.40   0.0696
      0.50   0.0690
      0.55   0.0655
      0.60   0.0582
      0.65   0.0527
      0.70   0.0468
      0.75   0.0427
      0.80   0.0374
      0.85   0.0302
      0.90   0.0239
      0.95   0.0164
      1.10  -0.0060
      1.50  -0.0660
    </tableData>
  </table>
</propeller>
