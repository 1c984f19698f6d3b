<?xml version="1.0"?>
<!--
  wing15_ellarge aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 25% chord from 0.1 m, 0.799 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2027 m aft of the root leading edge (vortex-lattice neutral
  point 0.2186 m minus a 7% static margin of the 0.2281 m MAC).
  Forces in wind axes (lift, drag, side), moments in body axes; rates normalised with c/2V, b/2V.
  de > 0: elevons trailing edge down (nose down); da > 0: rolls right (right elevon up).
  Lift, drag and moment: rows alpha (deg), columns true airspeed (ft/s: 7, 9, 11, 13, 15, 18 m/s).
  Stability and control derivatives (per rad): tables against alpha, through the lift (they vary with CL).
  de, da in the lift, moment and side terms: effective deflections (large-throw loss, DATCOM K').
-->
<aerodynamics>
    <!-- Elevon positions (trailing edge up positive) to de (trailing edge down) and da (roll right). -->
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
    <function name="aero/elevon-left-eff-rad">
      <table>
        <independentVar lookup="row"> fcs/elevon-left-pos-rad </independentVar>
        <tableData>
                -0.5236   -0.3037
                -0.4363    -0.288
                -0.3491   -0.2618
                -0.2618   -0.2304
                -0.1745   -0.1745
                      0         0
                 0.1745    0.1745
                 0.2618    0.2304
                 0.3491    0.2618
                 0.4363     0.288
                 0.5236    0.3037
        </tableData>
      </table>
    </function>
    <function name="aero/elevon-right-eff-rad">
      <table>
        <independentVar lookup="row"> fcs/elevon-right-pos-rad </independentVar>
        <tableData>
                -0.5236   -0.3037
                -0.4363    -0.288
                -0.3491   -0.2618
                -0.2618   -0.2304
                -0.1745   -0.1745
                      0         0
                 0.1745    0.1745
                 0.2618    0.2304
                 0.3491    0.2618
                 0.4363     0.288
                 0.5236    0.3037
        </tableData>
      </table>
    </function>
    <!-- Lift, moments and side force take the effective deflections; the deflection drag the geometric ones. -->
    <function name="aero/de-eff-rad">
      <product>
        <value> -0.5 </value>
        <sum> <property> aero/elevon-left-eff-rad </property> <property> aero/elevon-right-eff-rad </property> </sum>
      </product>
    </function>
    <function name="aero/da-eff-rad">
      <product>
        <value> 0.5 </value>
        <difference> <property> aero/elevon-right-eff-rad </property> <property> aero/elevon-left-eff-rad </property> </difference>
      </product>
    </function>
    <function name="aero/cl-basic">
        <table>
          <independentVar lookup="row"> aero/alpha-deg </independentVar>
          <independentVar lookup="column"> velocities/vt-fps </independentVar>
          <tableData>
                      22.97     29.53     36.09     42.65     49.21     59.06
              -90         0         0         0         0         0         0
              -60   -0.5196   -0.5196   -0.5196   -0.5196   -0.5196   -0.5196
              -40   -0.5909   -0.5909   -0.5909   -0.5909   -0.5909   -0.5909
              -30   -0.5196   -0.5196   -0.5196   -0.5196   -0.5196   -0.5196
              -16    -0.601   -0.6219   -0.6329   -0.6396   -0.6454   -0.6486
              -14   -0.5578   -0.5789   -0.5921   -0.6014   -0.6092    -0.614
              -12   -0.5212   -0.5425   -0.5578   -0.5694   -0.5792    -0.587
              -10   -0.4916   -0.5142   -0.5336   -0.5524   -0.5709   -0.5919
               -8    -0.479   -0.5078   -0.5368   -0.5624   -0.5824   -0.5978
               -6    -0.482   -0.4998   -0.5072   -0.5085   -0.5074   -0.5049
               -4   -0.3746   -0.3746   -0.3746   -0.3746   -0.3746   -0.3746
               -2   -0.2152   -0.2152   -0.2152   -0.2152   -0.2152   -0.2152
                0  -0.05579  -0.05579  -0.05579  -0.05579  -0.05579  -0.05579
                2    0.1036    0.1036    0.1036    0.1036    0.1036    0.1036
                4     0.263     0.263     0.263     0.263     0.263     0.263
                6    0.4224    0.4224    0.4224    0.4224    0.4224    0.4224
                8    0.5818    0.5818    0.5818    0.5818    0.5818    0.5818
               10    0.7386      0.74    0.7406    0.7408     0.741    0.7411
               12    0.8376    0.8459      0.85    0.8524    0.8542    0.8564
               14    0.8553    0.8712    0.8793     0.884    0.8875     0.892
               16    0.7722    0.7945    0.8063    0.8133    0.8187    0.8257
               18    0.6403    0.6608    0.6719    0.6786    0.6837    0.6905
               20    0.5314     0.545    0.5526    0.5572    0.5608    0.5655
               22     0.464    0.4696    0.4727    0.4746    0.4761    0.4781
               24    0.4574     0.459    0.4599    0.4605     0.461    0.4616
               30    0.5196    0.5196    0.5196    0.5196    0.5196    0.5196
               40    0.5909    0.5909    0.5909    0.5909    0.5909    0.5909
               60    0.5196    0.5196    0.5196    0.5196    0.5196    0.5196
               90         0         0         0         0         0         0
          </tableData>
        </table>
    </function>
    <function name="aero/cl-static">
      <sum>
        <property> aero/cl-basic </property>
        <product>
          <property> aero/de-eff-rad </property>
          <table>
            <independentVar lookup="row"> aero/alpha-deg </independentVar>
            <tableData>
                 -8     2.115
                 -4     2.115
                  0     2.158
                  2     2.168
                  4     2.178
                  6     2.176
                  8     2.175
                 10     2.162
                 12     2.153
                 14     2.151
                 16     2.157
                 18     2.168
                 20     2.175
                 25     2.176
                 30     2.176
            </tableData>
          </table>
        </product>
      </sum>
    </function>

    <axis name="LIFT">
      <function name="aero/force/lift">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <property> aero/cl-static </property>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8     4.942
                     -4     4.942
                      0     4.992
                      2     5.012
                      4     5.031
                      6     5.045
                      8     5.059
                     10     5.066
                     12     5.071
                     14     5.073
                     16     5.069
                     18     5.063
                     20     5.056
                     25     5.049
                     30     5.049
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <!-- Profile and induced drag (AeroBuildup) + 0.0170 off-wing parasitic + 0.0055 surface finish; elevon deflection drag
           0.1857 per rad^2 (NeuralFoil section, elevon-span share). -->
      <function name="aero/force/drag">
        <product>
          <property> aero/qbar-psf </property>
          <property> metrics/Sw-sqft </property>
          <sum>
            <table>
              <independentVar lookup="row"> aero/alpha-deg </independentVar>
              <independentVar lookup="column"> velocities/vt-fps </independentVar>
              <tableData>
                          22.97     29.53     36.09     42.65     49.21     59.06
                  -90      1.23      1.23      1.23      1.23      1.23      1.23
                  -60      0.93      0.93      0.93      0.93      0.93      0.93
                  -40    0.5258    0.5258    0.5258    0.5258    0.5258    0.5258
                  -30      0.33      0.33      0.33      0.33      0.33      0.33
                  -16    0.2291    0.2293    0.2239    0.2167    0.2104    0.2035
                  -14    0.2046    0.2041    0.1983    0.1909    0.1843     0.177
                  -12    0.1788    0.1772    0.1709    0.1632    0.1566    0.1495
                  -10    0.1518     0.149    0.1419    0.1335    0.1261    0.1173
                   -8    0.1225    0.1172    0.1079    0.0983   0.09092   0.08371
                   -6   0.08445   0.08066   0.07394   0.06725   0.06181    0.0567
                   -4   0.05588   0.05287   0.04973   0.04702    0.0452   0.04341
                   -2   0.04285   0.04114    0.0394   0.03784   0.03686   0.03597
                    0   0.03757   0.03581   0.03455   0.03366   0.03298   0.03226
                    2   0.03811   0.03627   0.03495   0.03398   0.03322   0.03232
                    4   0.04136   0.03907   0.03764   0.03668   0.03598   0.03521
                    6   0.04622   0.04372   0.04223    0.0412   0.04046   0.03968
                    8    0.0528   0.05072   0.04929   0.04814   0.04725   0.04631
                   10   0.06233   0.06067   0.05915   0.05773   0.05659   0.05537
                   12   0.07478   0.07345   0.07177   0.06999    0.0685   0.06687
                   14    0.0894   0.08835   0.08643   0.08425   0.08243   0.08045
                   16    0.1109     0.109    0.1059    0.1029    0.1006   0.09824
                   18    0.1365    0.1341     0.131    0.1279    0.1255     0.123
                   20    0.1703    0.1674    0.1619    0.1584    0.1564    0.1545
                   22    0.2015    0.2009    0.1979    0.1954    0.1934    0.1916
                   24    0.2293    0.2295    0.2293    0.2286    0.2277     0.227
                   30      0.33      0.33      0.33      0.33      0.33      0.33
                   40    0.5258    0.5258    0.5258    0.5258    0.5258    0.5258
                   60      0.93      0.93      0.93      0.93      0.93      0.93
                   90      1.23      1.23      1.23      1.23      1.23      1.23
              </tableData>
            </table>
            <product> <value> 0.1857 </value> <property> aero/de-rad </property> <property> aero/de-rad </property> </product>
            <product> <value> 0.1857 </value> <property> aero/da-rad </property> <property> aero/da-rad </property> </product>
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
            <product>
              <property> aero/beta-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.1516
                     -4   -0.1516
                      0   -0.1593
                      2   -0.1588
                      4   -0.1582
                      6   -0.1531
                      8   -0.1479
                     10   -0.1382
                     12   -0.1315
                     14   -0.1297
                     16   -0.1342
                     18   -0.1424
                     20   -0.1488
                     25   -0.1515
                     30   -0.1515
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2749
                     -4   -0.2749
                      0   -0.1788
                      2   -0.1303
                      4  -0.08178
                      6  -0.03308
                      8   0.01563
                     10    0.0641
                     12   0.09751
                     14    0.1065
                     16   0.08418
                     18   0.04312
                     20  0.006695
                     25  -0.01875
                     30  -0.01875
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.03574
                     -4   0.03574
                      0   0.05269
                      2   0.06103
                      4   0.06938
                      6   0.07755
                      8   0.08573
                     10   0.09366
                     12   0.09913
                     14    0.1006
                     16   0.09695
                     18   0.09023
                     20   0.08423
                     25   0.07996
                     30   0.07996
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1233
                     -4    0.1233
                      0   0.09521
                      2   0.08128
                      4   0.06736
                      6   0.05383
                      8   0.04031
                     10   0.02749
                     12   0.01866
                     14   0.01629
                     16   0.02218
                     18   0.03304
                     20   0.04279
                     25   0.04985
                     30   0.04985
                </tableData>
              </table>
            </product>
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
            <product>
              <property> aero/beta-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8 -0.004655
                     -4 -0.004655
                      0  -0.03386
                      2  -0.04838
                      4  -0.06291
                      6  -0.07727
                      8  -0.09164
                     10   -0.1057
                     12   -0.1154
                     14    -0.118
                     16   -0.1116
                     18  -0.09963
                     20  -0.08901
                     25   -0.0815
                     30   -0.0815
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4958
                     -4   -0.4958
                      0   -0.5102
                      2   -0.5162
                      4   -0.5222
                      6   -0.5269
                      8   -0.5316
                     10    -0.535
                     12   -0.5374
                     14    -0.538
                     16   -0.5364
                     18   -0.5336
                     20   -0.5308
                     25   -0.5283
                     30   -0.5283
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06085
                     -4  -0.06085
                      0  -0.01214
                      2   0.01224
                      4   0.03663
                      6   0.06092
                      8   0.08522
                     10    0.1092
                     12    0.1257
                     14    0.1302
                     16    0.1191
                     18   0.09882
                     20   0.08076
                     25   0.06807
                     30   0.06807
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.4293
                     -4    0.4293
                      0    0.4454
                      2    0.4504
                      4    0.4554
                      6    0.4573
                      8    0.4592
                     10    0.4579
                     12    0.4571
                     14    0.4569
                     16    0.4574
                     18    0.4585
                     20    0.4588
                     25    0.4579
                     30    0.4579
                </tableData>
              </table>
            </product>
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
            <table>
              <independentVar lookup="row"> aero/alpha-deg </independentVar>
              <independentVar lookup="column"> velocities/vt-fps </independentVar>
              <tableData>
                          22.97     29.53     36.09     42.65     49.21     59.06
                  -90    0.3517    0.3517    0.3517    0.3517    0.3517    0.3517
                  -60    0.3045    0.3045    0.3045    0.3045    0.3045    0.3045
                  -40     0.226     0.226     0.226     0.226     0.226     0.226
                  -30    0.1758    0.1758    0.1758    0.1758    0.1758    0.1758
                  -16    0.1187    0.1307     0.127    0.1176    0.1093   0.09923
                  -14    0.1012    0.1115    0.1088    0.1012   0.09434   0.08557
                  -12    0.0856   0.09398   0.09169   0.08491    0.0783   0.06894
                  -10   0.07009    0.0753    0.0711   0.06254   0.05477   0.04563
                   -8   0.04872   0.04997   0.04598    0.0409   0.03768   0.03522
                   -6   0.03337     0.037   0.03755   0.03658   0.03601    0.0343
                   -4   0.03168   0.03168   0.03168   0.03168   0.03168   0.03168
                   -2    0.0212    0.0212    0.0212    0.0212    0.0212    0.0212
                    0   0.01071   0.01071   0.01071   0.01071   0.01071   0.01071
                    2 0.0002192 0.0002192 0.0002192 0.0002192 0.0002192 0.0002192
                    4  -0.01027  -0.01027  -0.01027  -0.01027  -0.01027  -0.01027
                    6  -0.02076  -0.02076  -0.02076  -0.02076  -0.02076  -0.02076
                    8  -0.03125  -0.03125  -0.03125  -0.03125  -0.03125  -0.03125
                   10  -0.03592  -0.03891  -0.03915  -0.03834  -0.03742  -0.03635
                   12  -0.04145  -0.04688  -0.04731  -0.04574  -0.04402  -0.04205
                   14  -0.04558  -0.05322  -0.05409  -0.05222  -0.05007  -0.04762
                   16  -0.05563  -0.06263  -0.06276  -0.06024  -0.05766  -0.05483
                   18  -0.07465  -0.07886  -0.07817  -0.07585  -0.07351   -0.0708
                   20   -0.1043   -0.1027   -0.1003  -0.09809  -0.09612  -0.09433
                   22   -0.1275   -0.1283   -0.1272   -0.1242   -0.1226   -0.1215
                   24   -0.1423   -0.1428   -0.1425    -0.142   -0.1413   -0.1405
                   30   -0.1758   -0.1758   -0.1758   -0.1758   -0.1758   -0.1758
                   40    -0.226    -0.226    -0.226    -0.226    -0.226    -0.226
                   60   -0.3045   -0.3045   -0.3045   -0.3045   -0.3045   -0.3045
                   90   -0.3517   -0.3517   -0.3517   -0.3517   -0.3517   -0.3517
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8     -1.66
                     -4     -1.66
                      0    -1.717
                      2    -1.741
                      4    -1.764
                      6    -1.784
                      8    -1.804
                     10    -1.819
                     12    -1.829
                     14    -1.832
                     16    -1.825
                     18    -1.812
                     20      -1.8
                     25     -1.79
                     30     -1.79
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.6642
                     -4   -0.6642
                      0   -0.6965
                      2   -0.7082
                      4   -0.7199
                      6   -0.7269
                      8    -0.734
                     10   -0.7362
                     12   -0.7377
                     14   -0.7381
                     16   -0.7371
                     18   -0.7352
                     20   -0.7327
                     25    -0.729
                     30    -0.729
                </tableData>
              </table>
            </product>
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
            <product>
              <property> aero/beta-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.04307
                     -4   0.03895
                      0    0.0258
                      2   0.02129
                      4   0.01821
                      6    0.0165
                      8    0.0162
                     10   0.01731
                     12   0.01889
                     14   0.01942
                     16   0.01818
                     18   0.01666
                     20   0.01615
                     25   0.01626
                     30   0.01626
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1022
                     -4    0.1022
                      0   0.03165
                      2 -0.003692
                      4  -0.03904
                      6  -0.07429
                      8   -0.1095
                     10   -0.1444
                     12   -0.1684
                     14   -0.1748
                     16   -0.1588
                     18   -0.1293
                     20   -0.1031
                     25  -0.08465
                     30  -0.08465
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01699
                     -4  -0.01699
                      0  -0.01713
                      2  -0.01686
                      4  -0.01659
                      6  -0.01617
                      8  -0.01574
                     10  -0.01311
                     12   -0.0113
                     14  -0.01081
                     16  -0.01202
                     18  -0.01425
                     20  -0.01582
                     25  -0.01604
                     30  -0.01604
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.02555
                     -4  -0.02555
                      0  -0.01003
                      2 -0.002134
                      4  0.005758
                      6   0.01363
                      8   0.02149
                     10   0.02916
                     12   0.03444
                     14   0.03585
                     16   0.03233
                     18   0.02584
                     20   0.02005
                     25   0.01594
                     30   0.01594
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
