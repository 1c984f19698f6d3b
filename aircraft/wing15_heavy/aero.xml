<?xml version="1.0"?>
<!--
  wing15_heavy aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.297 m^2, winglets 0.12 m / 0.015 m^2, elevons 20% chord from 0.15 m, 0.9 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.1985 m aft of the root leading edge (vortex-lattice neutral
  point 0.2128 m minus a 7% static margin of the 0.2053 m MAC).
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
              -16   -0.6023    -0.623   -0.6383   -0.6461   -0.6511   -0.6561
              -14   -0.5582   -0.5782   -0.5949   -0.6048   -0.6121   -0.6194
              -12   -0.5205   -0.5402   -0.5581   -0.5701   -0.5793   -0.5892
              -10   -0.4896   -0.5099   -0.5302   -0.5465   -0.5622   -0.5827
               -8   -0.4738   -0.4979   -0.5253     -0.55   -0.5708   -0.5935
               -6   -0.4762   -0.4937   -0.5088   -0.5168   -0.5181   -0.5165
               -4   -0.3827   -0.3827   -0.3827   -0.3827   -0.3827   -0.3827
               -2     -0.22     -0.22     -0.22     -0.22     -0.22     -0.22
                0   -0.0573   -0.0573   -0.0573   -0.0573   -0.0573   -0.0573
                2    0.1054    0.1054    0.1054    0.1054    0.1054    0.1054
                4    0.2681    0.2681    0.2681    0.2681    0.2681    0.2681
                6    0.4308    0.4308    0.4308    0.4308    0.4308    0.4308
                8    0.5935    0.5935    0.5935    0.5935    0.5935    0.5935
               10     0.749     0.752    0.7533     0.754    0.7543    0.7548
               12    0.8368    0.8479    0.8534    0.8568    0.8589    0.8613
               14    0.8394      0.86    0.8705    0.8769     0.881    0.8856
               16    0.7435    0.7699     0.784    0.7928    0.7985    0.8051
               18    0.6123    0.6351    0.6476    0.6557    0.6608    0.6669
               20    0.5123    0.5269     0.535    0.5403    0.5438    0.5479
               22    0.4564     0.462    0.4652    0.4674    0.4687    0.4704
               24    0.4552    0.4567    0.4577    0.4583    0.4587    0.4592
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
                 -8     1.636
                 -4     1.636
                  0     1.668
                  2     1.677
                  4     1.686
                  6     1.688
                  8     1.689
                 10     1.684
                 12      1.68
                 14     1.679
                 16     1.682
                 18     1.687
                 20     1.689
                 25     1.688
                 30     1.688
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
                     -8     5.008
                     -4     5.008
                      0     5.056
                      2     5.076
                      4     5.095
                      6     5.109
                      8     5.124
                     10     5.132
                     12     5.137
                     14     5.138
                     16     5.134
                     18     5.126
                     20     5.118
                     25     5.112
                     30     5.112
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <!-- Profile and induced drag (AeroBuildup) + 0.0170 off-wing parasitic + 0.0055 surface finish; elevon deflection drag
           0.1375 per rad^2 (NeuralFoil section, elevon-span share). -->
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
                  -16    0.2294    0.2316    0.2287     0.223     0.217    0.2096
                  -14    0.2052    0.2066    0.2033    0.1974    0.1911    0.1833
                  -12    0.1799    0.1801    0.1761    0.1698    0.1633    0.1555
                  -10    0.1534    0.1522    0.1473    0.1405    0.1333    0.1243
                   -8    0.1248    0.1214    0.1146     0.106   0.09806   0.08919
                   -6   0.08628   0.08381   0.07846   0.07245   0.06695   0.06071
                   -4   0.05721   0.05469   0.05166   0.04888    0.0467   0.04453
                   -2    0.0439   0.04195    0.0404    0.0389    0.0377    0.0366
                    0   0.03838   0.03662   0.03526   0.03428   0.03354   0.03275
                    2   0.03897   0.03706   0.03566   0.03463   0.03382   0.03287
                    4   0.04234   0.03985   0.03824   0.03715   0.03637   0.03552
                    6   0.04724   0.04436   0.04267   0.04152   0.04069   0.03979
                    8   0.05339   0.05096   0.04946   0.04829   0.04734   0.04628
                   10   0.06235   0.06047   0.05908   0.05775   0.05656   0.05519
                   12   0.07414   0.07273   0.07137   0.06981   0.06832   0.06654
                   14   0.08857   0.08743   0.08593     0.084   0.08214   0.07996
                   16    0.1108     0.109    0.1065    0.1036    0.1011   0.09837
                   18    0.1377     0.135    0.1323    0.1295     0.127    0.1241
                   20    0.1733    0.1707    0.1663    0.1613    0.1585    0.1562
                   22    0.2013    0.2016    0.2006    0.1979    0.1957    0.1933
                   24    0.2292    0.2294    0.2294    0.2292    0.2287    0.2277
                   30      0.33      0.33      0.33      0.33      0.33      0.33
                   40    0.5258    0.5258    0.5258    0.5258    0.5258    0.5258
                   60      0.93      0.93      0.93      0.93      0.93      0.93
                   90      1.23      1.23      1.23      1.23      1.23      1.23
              </tableData>
            </table>
            <product> <value> 0.1375 </value> <property> aero/de-rad </property> <property> aero/de-rad </property> </product>
            <product> <value> 0.1375 </value> <property> aero/da-rad </property> <property> aero/da-rad </property> </product>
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
                     -8   -0.1873
                     -4   -0.1873
                      0   -0.1882
                      2   -0.1843
                      4   -0.1804
                      6    -0.172
                      8   -0.1636
                     10    -0.151
                     12    -0.143
                     14   -0.1417
                     16   -0.1485
                     18   -0.1593
                     20   -0.1666
                     25   -0.1702
                     30   -0.1702
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2782
                     -4   -0.2782
                      0   -0.1801
                      2   -0.1306
                      4  -0.08111
                      6  -0.03143
                      8   0.01826
                     10     0.067
                     12   0.09757
                     14    0.1028
                     16   0.07636
                     18   0.03477
                     20 0.0004007
                     25  -0.02082
                     30  -0.02082
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.04962
                     -4   0.04962
                      0   0.06435
                      2   0.07156
                      4   0.07876
                      6   0.08578
                      8   0.09279
                     10   0.09946
                     12    0.1036
                     14    0.1043
                     16    0.1007
                     18   0.09505
                     20   0.09027
                     25   0.08727
                     30   0.08727
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1032
                     -4    0.1032
                      0   0.08264
                      2   0.07175
                      4   0.06085
                      6   0.04956
                      8   0.03828
                     10   0.02702
                     12   0.01996
                     14   0.01877
                     16   0.02486
                     18   0.03446
                     20   0.04233
                     25   0.04715
                     30   0.04715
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
                     -8   0.00681
                     -4   0.00681
                      0  -0.03283
                      2  -0.05257
                      4  -0.07231
                      6  -0.09187
                      8   -0.1114
                     10   -0.1304
                     12   -0.1423
                     14   -0.1443
                     16    -0.134
                     18   -0.1178
                     20   -0.1044
                     25  -0.09604
                     30  -0.09604
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5198
                     -4   -0.5198
                      0   -0.5317
                      2   -0.5363
                      4   -0.5409
                      6   -0.5442
                      8   -0.5474
                     10   -0.5494
                     12   -0.5506
                     14   -0.5508
                     16   -0.5497
                     18   -0.5481
                     20   -0.5463
                     25   -0.5449
                     30   -0.5449
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06534
                     -4  -0.06534
                      0  -0.01286
                      2   0.01342
                      4   0.03969
                      6   0.06587
                      8   0.09204
                     10    0.1175
                     12    0.1335
                     14    0.1362
                     16    0.1224
                     18    0.1007
                     20   0.08263
                     25   0.07145
                     30   0.07145
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.3706
                     -4    0.3706
                      0    0.3832
                      2    0.3876
                      4    0.3919
                      6    0.3944
                      8    0.3968
                     10    0.3973
                     12    0.3975
                     14    0.3976
                     16    0.3974
                     18     0.397
                     20     0.396
                     25    0.3949
                     30    0.3949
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
                  -90    0.3485    0.3485    0.3485    0.3485    0.3485    0.3485
                  -60    0.3018    0.3018    0.3018    0.3018    0.3018    0.3018
                  -40     0.224     0.224     0.224     0.224     0.224     0.224
                  -30    0.1742    0.1742    0.1742    0.1742    0.1742    0.1742
                  -16    0.1184    0.1387    0.1433    0.1382    0.1303    0.1198
                  -14    0.1008    0.1174    0.1217    0.1179    0.1116    0.1029
                  -12   0.08531   0.09824    0.1018   0.09855   0.09298   0.08441
                  -10   0.07015   0.07851   0.07964   0.07447   0.06681   0.05659
                   -8   0.04871   0.05124   0.05011    0.0463   0.04277     0.039
                   -6   0.03399   0.03661   0.03971   0.04134   0.04144   0.04023
                   -4    0.0354    0.0354    0.0354    0.0354    0.0354    0.0354
                   -2   0.02439   0.02439   0.02439   0.02439   0.02439   0.02439
                    0   0.01338   0.01338   0.01338   0.01338   0.01338   0.01338
                    2  0.002375  0.002375  0.002375  0.002375  0.002375  0.002375
                    4 -0.008632 -0.008632 -0.008632 -0.008632 -0.008632 -0.008632
                    6  -0.01964  -0.01964  -0.01964  -0.01964  -0.01964  -0.01964
                    8  -0.03065  -0.03065  -0.03065  -0.03065  -0.03065  -0.03065
                   10  -0.03278  -0.03771  -0.03929  -0.03913  -0.03835  -0.03719
                   12  -0.03642  -0.04539  -0.04827  -0.04791  -0.04639  -0.04419
                   14  -0.03943  -0.05204  -0.05646  -0.05626   -0.0544  -0.05153
                   16  -0.05167  -0.06377   -0.0677  -0.06698  -0.06464  -0.06121
                   18  -0.07324  -0.08259  -0.08456  -0.08327  -0.08118  -0.07824
                   20   -0.1084   -0.1106   -0.1067   -0.1045   -0.1026   -0.1002
                   22   -0.1273   -0.1295   -0.1298   -0.1286   -0.1257   -0.1239
                   24   -0.1412    -0.142   -0.1422    -0.142   -0.1416   -0.1407
                   30   -0.1742   -0.1742   -0.1742   -0.1742   -0.1742   -0.1742
                   40    -0.224    -0.224    -0.224    -0.224    -0.224    -0.224
                   60   -0.3018   -0.3018   -0.3018   -0.3018   -0.3018   -0.3018
                   90   -0.3485   -0.3485   -0.3485   -0.3485   -0.3485   -0.3485
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.894
                     -4    -1.894
                      0    -1.958
                      2    -1.986
                      4    -2.013
                      6    -2.035
                      8    -2.058
                     10    -2.075
                     12    -2.086
                     14    -2.087
                     16    -2.078
                     18    -2.064
                     20     -2.05
                     25     -2.04
                     30     -2.04
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.6172
                     -4   -0.6172
                      0   -0.6454
                      2   -0.6563
                      4   -0.6672
                      6   -0.6746
                      8   -0.6821
                     10   -0.6859
                     12   -0.6882
                     14   -0.6886
                     16   -0.6866
                     18   -0.6834
                     20   -0.6794
                     25   -0.6762
                     30   -0.6762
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
                     -8   0.04744
                     -4   0.04391
                      0   0.02964
                      2    0.0246
                      4     0.021
                      6    0.0188
                      8   0.01804
                     10   0.01868
                     12   0.01979
                     14   0.02004
                     16   0.01896
                     18    0.0181
                     20   0.01815
                     25   0.01852
                     30   0.01852
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1069
                     -4    0.1069
                      0    0.0334
                      2 -0.003451
                      4   -0.0403
                      6  -0.07705
                      8   -0.1138
                     10   -0.1496
                     12   -0.1721
                     14   -0.1759
                     16   -0.1565
                     18   -0.1259
                     20   -0.1006
                     25   -0.0849
                     30   -0.0849
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01848
                     -4  -0.01848
                      0  -0.01869
                      2  -0.01844
                      4  -0.01818
                      6  -0.01776
                      8  -0.01733
                     10  -0.01447
                     12  -0.01268
                     14  -0.01237
                     16  -0.01392
                     18  -0.01636
                     20  -0.01748
                     25  -0.01767
                     30  -0.01767
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.0233
                     -4   -0.0233
                      0 -0.009168
                      2 -0.001776
                      4  0.005616
                      6   0.01319
                      8   0.02076
                     10   0.02823
                     12   0.03292
                     14   0.03371
                     16   0.02967
                     18   0.02329
                     20   0.01804
                     25   0.01481
                     30   0.01481
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
