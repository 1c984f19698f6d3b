<?xml version="1.0"?>
<!--
  wing15_wl20 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.2 m / 0.025 m^2, elevons 20% chord from 0.15 m, 0.799 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2036 m aft of the root leading edge (vortex-lattice neutral
  point 0.2195 m minus a 7% static margin of the 0.2281 m MAC).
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
              -16   -0.6015   -0.6236   -0.6355   -0.6419   -0.6469   -0.6495
              -14    -0.558   -0.5805   -0.5947   -0.6036   -0.6106   -0.6148
              -12   -0.5211   -0.5442   -0.5604   -0.5717   -0.5807   -0.5882
              -10   -0.4913   -0.5161   -0.5367   -0.5553   -0.5726   -0.5923
               -8   -0.4783   -0.5094   -0.5386   -0.5631   -0.5823   -0.5961
               -6   -0.4781   -0.4975   -0.5073   -0.5097   -0.5081   -0.5054
               -4   -0.3755   -0.3755   -0.3755   -0.3755   -0.3755   -0.3755
               -2   -0.2157   -0.2157   -0.2157   -0.2157   -0.2157   -0.2157
                0  -0.05595  -0.05595  -0.05595  -0.05595  -0.05595  -0.05595
                2    0.1038    0.1038    0.1038    0.1038    0.1038    0.1038
                4    0.2636    0.2636    0.2636    0.2636    0.2636    0.2636
                6    0.4234    0.4234    0.4234    0.4234    0.4234    0.4234
                8    0.5831    0.5831    0.5831    0.5831    0.5831    0.5831
               10      0.74    0.7415    0.7421    0.7424    0.7426    0.7427
               12    0.8382    0.8466    0.8508    0.8532     0.855    0.8573
               14    0.8549    0.8709    0.8791    0.8838    0.8873    0.8919
               16    0.7707     0.793    0.8048    0.8118    0.8172    0.8242
               18    0.6386    0.6589      0.67    0.6766    0.6818    0.6885
               20    0.5301    0.5436    0.5511    0.5557    0.5593     0.564
               22    0.4635     0.469     0.472    0.4739    0.4754    0.4774
               24    0.4572    0.4588    0.4597    0.4603    0.4608    0.4614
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
                 -8       1.6
                 -4       1.6
                  0     1.637
                  2     1.648
                  4     1.659
                  6     1.662
                  8     1.666
                 10     1.662
                 12     1.659
                 14     1.658
                 16      1.66
                 18     1.664
                 20     1.665
                 25     1.663
                 30     1.663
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
                     -8     4.909
                     -4     4.909
                      0     4.972
                      2     4.999
                      4     5.026
                      6     5.047
                      8     5.069
                     10     5.084
                     12     5.095
                     14     5.098
                     16     5.091
                     18     5.077
                     20     5.065
                     25     5.054
                     30     5.054
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <!-- Profile and induced drag (AeroBuildup) + 0.0170 off-wing parasitic + 0.0055 surface finish; elevon deflection drag
           0.1441 per rad^2 (NeuralFoil section, elevon-span share). -->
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
                  -16    0.2287    0.2281    0.2226    0.2155    0.2094    0.2025
                  -14    0.2045    0.2031    0.1972    0.1899    0.1835    0.1762
                  -12    0.1788    0.1765      0.17    0.1625    0.1559    0.1488
                  -10     0.152    0.1484    0.1411    0.1327    0.1252    0.1166
                   -8    0.1226    0.1166    0.1073   0.09784   0.09042   0.08303
                   -6   0.08472   0.08012   0.07347   0.06704   0.06178   0.05681
                   -4   0.05644   0.05313   0.04987   0.04718   0.04536   0.04354
                   -2   0.04368   0.04169   0.03991   0.03838   0.03739   0.03643
                    0   0.03852   0.03666   0.03531   0.03436   0.03365   0.03287
                    2     0.039   0.03705   0.03567   0.03464   0.03383   0.03289
                    4   0.04192   0.03954   0.03804   0.03701   0.03626   0.03544
                    6   0.04633   0.04371   0.04213   0.04104   0.04025   0.03941
                    8   0.05222   0.04998   0.04846   0.04727   0.04635   0.04537
                   10   0.06085   0.05897   0.05738   0.05595   0.05479   0.05355
                   12   0.07223    0.0706   0.06884   0.06707    0.0656   0.06399
                   14   0.08584   0.08437   0.08233   0.08017   0.07837    0.0764
                   16    0.1071    0.1047    0.1015   0.09847   0.09616   0.09378
                   18    0.1337     0.131    0.1276    0.1245     0.122    0.1194
                   20    0.1701     0.166    0.1601    0.1566    0.1545    0.1525
                   22    0.2014    0.2008    0.1978    0.1949    0.1928    0.1909
                   24    0.2293    0.2294    0.2292    0.2286    0.2277    0.2269
                   30      0.33      0.33      0.33      0.33      0.33      0.33
                   40    0.5258    0.5258    0.5258    0.5258    0.5258    0.5258
                   60      0.93      0.93      0.93      0.93      0.93      0.93
                   90      1.23      1.23      1.23      1.23      1.23      1.23
              </tableData>
            </table>
            <product> <value> 0.1441 </value> <property> aero/de-rad </property> <property> aero/de-rad </property> </product>
            <product> <value> 0.1441 </value> <property> aero/da-rad </property> <property> aero/da-rad </property> </product>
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
                     -8   -0.3723
                     -4   -0.3723
                      0   -0.3751
                      2   -0.3719
                      4   -0.3686
                      6   -0.3604
                      8   -0.3522
                     10   -0.3391
                     12   -0.3301
                     14   -0.3277
                     16   -0.3339
                     18    -0.345
                     20   -0.3538
                     25   -0.3581
                     30   -0.3581
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4039
                     -4   -0.4039
                      0   -0.2975
                      2   -0.2436
                      4   -0.1897
                      6   -0.1353
                      8  -0.08091
                     10  -0.02659
                     12   0.01053
                     14   0.02019
                     16 -0.005184
                     18  -0.05124
                     20   -0.0918
                     25   -0.1198
                     30   -0.1198
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1193
                     -4    0.1193
                      0    0.1434
                      2    0.1552
                      4    0.1669
                      6    0.1782
                      8    0.1896
                     10    0.2004
                     12    0.2077
                     14    0.2097
                     16    0.2046
                     18    0.1955
                     20    0.1873
                     25    0.1815
                     30    0.1815
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1506
                     -4    0.1506
                      0    0.1294
                      2    0.1179
                      4    0.1064
                      6   0.09428
                      8   0.08213
                     10    0.0696
                     12   0.06105
                     14   0.05882
                     16   0.06467
                     18   0.07529
                     20   0.08456
                     25   0.09081
                     30   0.09081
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
                     -8  -0.04132
                     -4  -0.04132
                      0  -0.07181
                      2  -0.08687
                      4   -0.1019
                      6   -0.1168
                      8   -0.1316
                     10    -0.146
                     12   -0.1559
                     14   -0.1584
                     16   -0.1517
                     18   -0.1395
                     20   -0.1286
                     25    -0.121
                     30    -0.121
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5075
                     -4   -0.5075
                      0   -0.5252
                      2   -0.5328
                      4   -0.5403
                      6   -0.5465
                      8   -0.5528
                     10   -0.5576
                     12    -0.561
                     14   -0.5618
                     16   -0.5596
                     18   -0.5554
                     20   -0.5515
                     25   -0.5483
                     30   -0.5483
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.04711
                     -4  -0.04711
                      0  0.003305
                      2    0.0285
                      4    0.0537
                      6   0.07877
                      8    0.1038
                     10    0.1285
                     12    0.1454
                     14    0.1498
                     16    0.1383
                     18    0.1173
                     20   0.09882
                     25   0.08593
                     30   0.08593
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.3555
                     -4    0.3555
                      0    0.3697
                      2    0.3748
                      4      0.38
                      6    0.3831
                      8    0.3863
                     10    0.3873
                     12    0.3881
                     14    0.3883
                     16    0.3878
                     18    0.3869
                     20    0.3856
                     25     0.384
                     30     0.384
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
                  -90    0.3468    0.3468    0.3468    0.3468    0.3468    0.3468
                  -60    0.3004    0.3004    0.3004    0.3004    0.3004    0.3004
                  -40    0.2229    0.2229    0.2229    0.2229    0.2229    0.2229
                  -30    0.1734    0.1734    0.1734    0.1734    0.1734    0.1734
                  -16    0.1026    0.1161    0.1139    0.1053   0.09714   0.08694
                  -14   0.08695   0.09845   0.09716   0.09036   0.08366   0.07486
                  -12   0.07331   0.08259   0.08154   0.07554   0.06906   0.05951
                  -10   0.05972   0.06537   0.06205   0.05398   0.04627   0.03712
                   -8   0.03986   0.04137   0.03875   0.03492   0.03216   0.03023
                   -6   0.02918   0.03307   0.03523   0.03529   0.03457   0.03255
                   -4   0.03074   0.03074   0.03074   0.03074   0.03074   0.03074
                   -2   0.02066   0.02066   0.02066   0.02066   0.02066   0.02066
                    0   0.01057   0.01057   0.01057   0.01057   0.01057   0.01057
                    2 0.0004912 0.0004912 0.0004912 0.0004912 0.0004912 0.0004912
                    4 -0.009592 -0.009592 -0.009592 -0.009592 -0.009592 -0.009592
                    6  -0.01968  -0.01968  -0.01968  -0.01968  -0.01968  -0.01968
                    8  -0.02976  -0.02976  -0.02976  -0.02976  -0.02976  -0.02976
                   10  -0.03324  -0.03662  -0.03701   -0.0362  -0.03525  -0.03411
                   12  -0.03761  -0.04375  -0.04441  -0.04283  -0.04102  -0.03893
                   14  -0.04046  -0.04931  -0.05068   -0.0489  -0.04664  -0.04402
                   16  -0.05018  -0.05849  -0.05911  -0.05665  -0.05392  -0.05087
                   18  -0.06994  -0.07528  -0.07495   -0.0726  -0.07011  -0.06719
                   20    -0.101  -0.09879  -0.09701   -0.0951  -0.09311  -0.09124
                   22   -0.1244   -0.1255   -0.1247   -0.1214   -0.1199    -0.119
                   24   -0.1399   -0.1404   -0.1402   -0.1397    -0.139   -0.1382
                   30   -0.1734   -0.1734   -0.1734   -0.1734   -0.1734   -0.1734
                   40   -0.2229   -0.2229   -0.2229   -0.2229   -0.2229   -0.2229
                   60   -0.3004   -0.3004   -0.3004   -0.3004   -0.3004   -0.3004
                   90   -0.3468   -0.3468   -0.3468   -0.3468   -0.3468   -0.3468
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.636
                     -4    -1.636
                      0     -1.71
                      2    -1.743
                      4    -1.775
                      6    -1.804
                      8    -1.832
                     10    -1.856
                     12    -1.872
                     14    -1.876
                     16    -1.865
                     18    -1.845
                     20    -1.826
                     25    -1.812
                     30    -1.812
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5729
                     -4   -0.5729
                      0   -0.6031
                      2   -0.6154
                      4   -0.6277
                      6   -0.6369
                      8   -0.6462
                     10   -0.6521
                     12   -0.6562
                     14   -0.6573
                     16   -0.6545
                     18   -0.6494
                     20   -0.6443
                     25   -0.6396
                     30   -0.6396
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
                     -8   0.09203
                     -4   0.08787
                      0   0.06625
                      2   0.05741
                      4      0.05
                      6    0.0439
                      8   0.03923
                     10   0.03592
                     12   0.03447
                     14    0.0342
                     16     0.035
                     18   0.03725
                     20   0.04005
                     25   0.04242
                     30   0.04242
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1293
                     -4    0.1293
                      0   0.05355
                      2   0.01556
                      4  -0.02242
                      6  -0.06035
                      8  -0.09828
                     10   -0.1358
                     12   -0.1614
                     14   -0.1681
                     16   -0.1506
                     18   -0.1188
                     20  -0.09068
                     25  -0.07118
                     30  -0.07118
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.0325
                     -4   -0.0325
                      0  -0.03262
                      2  -0.03236
                      4  -0.03211
                      6  -0.03169
                      8  -0.03128
                     10  -0.02875
                     12  -0.02702
                     14  -0.02657
                     16  -0.02775
                     18   -0.0299
                     20  -0.03136
                     25  -0.03158
                     30  -0.03158
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.03124
                     -4  -0.03124
                      0  -0.01744
                      2  -0.01035
                      4 -0.003262
                      6  0.003881
                      8   0.01102
                     10   0.01805
                     12   0.02285
                     14    0.0241
                     16   0.02082
                     18   0.01486
                     20  0.009594
                     25  0.005921
                     30  0.005921
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
