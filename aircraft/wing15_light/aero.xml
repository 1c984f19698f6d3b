<?xml version="1.0"?>
<!--
  wing15_light aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.363 m^2, winglets 0.12 m / 0.015 m^2, elevons 20% chord from 0.15 m, 0.7 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2065 m aft of the root leading edge (vortex-lattice neutral
  point 0.2241 m minus a 7% static margin of the 0.2510 m MAC).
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
              -16   -0.5996   -0.6199   -0.6293   -0.6359   -0.6397   -0.6395
              -14   -0.5577   -0.5795   -0.5917   -0.6008   -0.6059   -0.6068
              -12   -0.5224   -0.5457   -0.5605   -0.5722   -0.5802   -0.5867
              -10   -0.4947   -0.5215   -0.5438   -0.5654   -0.5832   -0.6003
               -8    -0.486   -0.5208   -0.5504   -0.5727   -0.5847   -0.5934
               -6   -0.4799   -0.4954   -0.4993   -0.4968    -0.495   -0.4919
               -4   -0.3666   -0.3666   -0.3666   -0.3666   -0.3666   -0.3666
               -2   -0.2106   -0.2106   -0.2106   -0.2106   -0.2106   -0.2106
                0  -0.05468  -0.05468  -0.05468  -0.05468  -0.05468  -0.05468
                2    0.1013    0.1013    0.1013    0.1013    0.1013    0.1013
                4    0.2572    0.2572    0.2572    0.2572    0.2572    0.2572
                6    0.4131    0.4131    0.4131    0.4131    0.4131    0.4131
                8    0.5691    0.5691    0.5691    0.5691    0.5691    0.5691
               10    0.7247     0.725     0.725     0.725     0.725     0.725
               12    0.8345    0.8406    0.8437    0.8455    0.8471    0.8495
               14    0.8661    0.8782    0.8845    0.8881    0.8915    0.8964
               16    0.7986    0.8174    0.8275    0.8334     0.839    0.8471
               18    0.6688    0.6871    0.6972    0.7032    0.7088    0.7172
               20     0.552    0.5648     0.572    0.5763    0.5804    0.5866
               22    0.4728    0.4782    0.4813    0.4832     0.485    0.4877
               24    0.4601    0.4617    0.4627    0.4633    0.4638    0.4647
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
                 -8     1.559
                 -4     1.559
                  0     1.587
                  2     1.595
                  4     1.602
                  6     1.603
                  8     1.603
                 10     1.597
                 12     1.592
                 14      1.59
                 16     1.593
                 18     1.598
                 20     1.603
                 25     1.603
                 30     1.603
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
                     -8     4.897
                     -4     4.897
                      0     4.938
                      2     4.952
                      4     4.966
                      6     4.974
                      8     4.982
                     10     4.984
                     12     4.985
                     14     4.985
                     16     4.984
                     18     4.983
                     20     4.982
                     25     4.977
                     30     4.977
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <!-- Profile and induced drag (AeroBuildup) + 0.0170 off-wing parasitic + 0.0055 surface finish; elevon deflection drag
           0.1475 per rad^2 (NeuralFoil section, elevon-span share). -->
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
                  -16    0.2281    0.2248    0.2172    0.2097    0.2037    0.1973
                  -14    0.2033    0.1994    0.1914    0.1836    0.1775     0.171
                  -12    0.1771    0.1723     0.164    0.1562    0.1501    0.1435
                  -10    0.1499    0.1439    0.1346    0.1257    0.1184    0.1105
                   -8    0.1196    0.1111    0.1005   0.09162   0.08542   0.07931
                   -6   0.08271   0.07653   0.06909   0.06259   0.05819   0.05475
                   -4   0.05501    0.0513     0.048   0.04569   0.04412   0.04271
                   -2   0.04224   0.04029   0.03842   0.03713   0.03634   0.03553
                    0   0.03686   0.03514   0.03398   0.03314   0.03255   0.03187
                    2   0.03736    0.0356   0.03437   0.03345   0.03271   0.03186
                    4   0.04046   0.03842   0.03716    0.0363   0.03567   0.03496
                    6    0.0454   0.04321   0.04186   0.04094   0.04028    0.0396
                    8   0.05238   0.05046   0.04905   0.04797   0.04716   0.04633
                   10   0.06236   0.06063   0.05898    0.0576   0.05657   0.05549
                   12   0.07531   0.07368   0.07169    0.0699   0.06852   0.06706
                   14   0.09023   0.08868    0.0864   0.08424   0.08257   0.08082
                   16    0.1108    0.1081    0.1048     0.102   0.09999   0.09799
                   18    0.1359    0.1329    0.1292    0.1261    0.1239    0.1218
                   20    0.1678    0.1625    0.1586    0.1562    0.1545    0.1527
                   22    0.2012    0.1987    0.1953    0.1926    0.1912    0.1901
                   24    0.2294    0.2294    0.2287    0.2275    0.2268    0.2261
                   30      0.33      0.33      0.33      0.33      0.33      0.33
                   40    0.5258    0.5258    0.5258    0.5258    0.5258    0.5258
                   60      0.93      0.93      0.93      0.93      0.93      0.93
                   90      1.23      1.23      1.23      1.23      1.23      1.23
              </tableData>
            </table>
            <product> <value> 0.1475 </value> <property> aero/de-rad </property> <property> aero/de-rad </property> </product>
            <product> <value> 0.1475 </value> <property> aero/da-rad </property> <property> aero/da-rad </property> </product>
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
                     -8   -0.1454
                     -4   -0.1454
                      0   -0.1499
                      2   -0.1476
                      4   -0.1453
                      6   -0.1383
                      8   -0.1314
                     10   -0.1198
                     12   -0.1109
                     14   -0.1082
                     16   -0.1122
                     18   -0.1218
                     20   -0.1311
                     25   -0.1356
                     30   -0.1356
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2521
                     -4   -0.2521
                      0   -0.1671
                      2   -0.1242
                      4  -0.08126
                      6  -0.03815
                      8  0.004959
                     10   0.04805
                     12   0.08087
                     14   0.09115
                     16   0.07639
                     18   0.04037
                     20  0.005779
                     25  -0.02136
                     30  -0.02136
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.03349
                     -4   0.03349
                      0   0.04887
                      2   0.05644
                      4   0.06402
                      6   0.07143
                      8   0.07885
                     10   0.08608
                     12   0.09158
                     14    0.0933
                     16   0.09083
                     18   0.08479
                     20   0.07899
                     25   0.07432
                     30   0.07432
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.09203
                     -4   0.09203
                      0   0.07329
                      2   0.06378
                      4   0.05428
                      6   0.04482
                      8   0.03536
                     10   0.02614
                     12   0.01911
                     14   0.01691
                     16   0.02007
                     18   0.02778
                     20   0.03519
                     25   0.04114
                     30   0.04114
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
                     -8  0.004301
                     -4  0.004301
                      0  -0.03258
                      2  -0.05094
                      4   -0.0693
                      6   -0.0875
                      8   -0.1057
                     10   -0.1236
                     12   -0.1373
                     14   -0.1416
                     16   -0.1354
                     18   -0.1204
                     20    -0.106
                     25  -0.09458
                     30  -0.09458
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4818
                     -4   -0.4818
                      0   -0.4928
                      2   -0.4971
                      4   -0.5014
                      6   -0.5044
                      8   -0.5075
                     10   -0.5093
                     12   -0.5107
                     14   -0.5112
                     16   -0.5105
                     18    -0.509
                     20   -0.5075
                     25   -0.5056
                     30   -0.5056
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06132
                     -4  -0.06132
                      0   -0.0113
                      2   0.01374
                      4   0.03878
                      6   0.06373
                      8   0.08867
                     10    0.1134
                     12    0.1322
                     14    0.1381
                     16    0.1297
                     18     0.109
                     20   0.08914
                     25   0.07344
                     30   0.07344
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8     0.337
                     -4     0.337
                      0    0.3475
                      2    0.3512
                      4     0.355
                      6    0.3571
                      8    0.3593
                     10    0.3599
                     12    0.3603
                     14    0.3604
                     16    0.3602
                     18    0.3598
                     20    0.3593
                     25     0.358
                     30     0.358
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
                  -90    0.3556    0.3556    0.3556    0.3556    0.3556    0.3556
                  -60     0.308     0.308     0.308     0.308     0.308     0.308
                  -40    0.2286    0.2286    0.2286    0.2286    0.2286    0.2286
                  -30    0.1778    0.1778    0.1778    0.1778    0.1778    0.1778
                  -16    0.1108    0.1169    0.1093    0.0999   0.09183   0.08204
                  -14   0.09397   0.09965   0.09368   0.08593     0.079   0.07006
                  -12   0.07888   0.08354   0.07821   0.07067   0.06316   0.05271
                  -10   0.06301   0.06441   0.05666   0.04775   0.04065   0.03253
                   -8   0.04094   0.04075   0.03663   0.03344   0.03205   0.03043
                   -6   0.03065   0.03426   0.03456   0.03385   0.03263    0.0303
                   -4   0.02937   0.02937   0.02937   0.02937   0.02937   0.02937
                   -2   0.01893   0.01893   0.01893   0.01893   0.01893   0.01893
                    0  0.008484  0.008484  0.008484  0.008484  0.008484  0.008484
                    2 -0.001958 -0.001958 -0.001958 -0.001958 -0.001958 -0.001958
                    4   -0.0124   -0.0124   -0.0124   -0.0124   -0.0124   -0.0124
                    6  -0.02284  -0.02284  -0.02284  -0.02284  -0.02284  -0.02284
                    8  -0.03329  -0.03329  -0.03329  -0.03329  -0.03329  -0.03329
                   10  -0.03891  -0.04092  -0.04046  -0.03942   -0.0385   -0.0375
                   12  -0.04524   -0.0488  -0.04783  -0.04581  -0.04407  -0.04221
                   14  -0.05001  -0.05548  -0.05459  -0.05213  -0.04998  -0.04769
                   16  -0.05831  -0.06326   -0.0616  -0.05858  -0.05604  -0.05338
                   18  -0.07545  -0.07831   -0.0763  -0.07335  -0.07082  -0.06817
                   20  -0.09975  -0.09928  -0.09766  -0.09528  -0.09357  -0.09156
                   22   -0.1275   -0.1279   -0.1243   -0.1223   -0.1215   -0.1205
                   24   -0.1436   -0.1438   -0.1432   -0.1423   -0.1415    -0.141
                   30   -0.1778   -0.1778   -0.1778   -0.1778   -0.1778   -0.1778
                   40   -0.2286   -0.2286   -0.2286   -0.2286   -0.2286   -0.2286
                   60    -0.308    -0.308    -0.308    -0.308    -0.308    -0.308
                   90   -0.3556   -0.3556   -0.3556   -0.3556   -0.3556   -0.3556
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.512
                     -4    -1.512
                      0    -1.556
                      2    -1.574
                      4    -1.593
                      6    -1.607
                      8    -1.621
                     10    -1.632
                     12     -1.64
                     14    -1.642
                     16    -1.639
                     18     -1.63
                     20    -1.622
                     25    -1.613
                     30    -1.613
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5621
                     -4   -0.5621
                      0   -0.5829
                      2   -0.5908
                      4   -0.5987
                      6   -0.6041
                      8   -0.6094
                     10    -0.612
                     12    -0.614
                     14   -0.6146
                     16   -0.6137
                     18   -0.6115
                     20   -0.6094
                     25   -0.6061
                     30   -0.6061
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
                     -8   0.04041
                     -4   0.03559
                      0   0.02346
                      2   0.01942
                      4   0.01677
                      6   0.01547
                      8   0.01556
                     10   0.01702
                     12   0.01907
                     14   0.02005
                     16   0.01874
                     18   0.01666
                     20   0.01557
                     25   0.01534
                     30   0.01534
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.09611
                     -4   0.09611
                      0   0.02932
                      2 -0.004144
                      4  -0.03761
                      6  -0.07098
                      8   -0.1044
                     10   -0.1375
                     12   -0.1627
                     14   -0.1706
                     16   -0.1593
                     18   -0.1316
                     20    -0.105
                     25  -0.08398
                     30  -0.08398
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01647
                     -4  -0.01647
                      0  -0.01652
                      2  -0.01626
                      4  -0.01599
                      6   -0.0156
                      8  -0.01521
                     10  -0.01306
                     12  -0.01142
                     14   -0.0109
                     16  -0.01164
                     18  -0.01344
                     20  -0.01517
                     25  -0.01545
                     30  -0.01545
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01822
                     -4  -0.01822
                      0 -0.007287
                      2 -0.001487
                      4  0.004313
                      6   0.01033
                      8   0.01635
                     10   0.02247
                     12   0.02713
                     14   0.02859
                     16    0.0265
                     18   0.02138
                     20   0.01647
                     25   0.01268
                     30   0.01268
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
