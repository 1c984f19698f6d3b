<?xml version="1.0"?>
<!--
  wing15_sm10 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 20% chord from 0.15 m, 0.799 kg (3S1P), margin 10%.
  Moment reference = CG at x 0.1958 m aft of the root leading edge (vortex-lattice neutral
  point 0.2186 m minus a 10% static margin of the 0.2281 m MAC).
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
              -16   -0.6003   -0.6224   -0.6343   -0.6408   -0.6458   -0.6484
              -14   -0.5571   -0.5797   -0.5938   -0.6028   -0.6097    -0.614
              -12   -0.5205   -0.5436   -0.5597   -0.5711   -0.5802   -0.5879
              -10    -0.491   -0.5158   -0.5364   -0.5552   -0.5727   -0.5925
               -8   -0.4783   -0.5094   -0.5386    -0.563   -0.5822   -0.5955
               -6   -0.4775   -0.4968   -0.5065   -0.5083   -0.5067   -0.5041
               -4   -0.3745   -0.3745   -0.3745   -0.3745   -0.3745   -0.3745
               -2   -0.2152   -0.2152   -0.2152   -0.2152   -0.2152   -0.2152
                0  -0.05592  -0.05592  -0.05592  -0.05592  -0.05592  -0.05592
                2    0.1034    0.1034    0.1034    0.1034    0.1034    0.1034
                4    0.2626    0.2626    0.2626    0.2626    0.2626    0.2626
                6    0.4219    0.4219    0.4219    0.4219    0.4219    0.4219
                8    0.5812    0.5812    0.5812    0.5812    0.5812    0.5812
               10     0.738    0.7394    0.7399    0.7401    0.7403    0.7404
               12    0.8373    0.8455    0.8497     0.852    0.8538    0.8561
               14    0.8554    0.8713    0.8794    0.8841    0.8875     0.892
               16    0.7729    0.7952    0.8069     0.814    0.8193    0.8263
               18    0.6411    0.6615    0.6726    0.6793    0.6845    0.6913
               20    0.5319    0.5456    0.5532    0.5578    0.5614    0.5661
               22    0.4643    0.4698    0.4729    0.4749    0.4764    0.4784
               24    0.4575    0.4591      0.46    0.4606    0.4611    0.4617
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
                 -8     1.567
                 -4     1.567
                  0     1.617
                  2      1.64
                  4     1.662
                  6     1.683
                  8     1.704
                 10     1.723
                 12     1.737
                 14      1.74
                 16     1.731
                 18     1.715
                 20     1.701
                 25      1.69
                 30      1.69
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
                     -8     5.226
                     -4     5.226
                      0     5.272
                      2      5.29
                      4     5.308
                      6     5.321
                      8     5.334
                     10     5.342
                     12     5.347
                     14     5.348
                     16     5.345
                     18     5.338
                     20     5.332
                     25     5.325
                     30     5.325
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
                  -16    0.2292    0.2287    0.2233    0.2162    0.2101    0.2032
                  -14    0.2047    0.2035    0.1977    0.1904     0.184    0.1767
                  -12     0.179    0.1767    0.1703    0.1628    0.1563    0.1492
                  -10     0.152    0.1485    0.1413     0.133    0.1256     0.117
                   -8    0.1226    0.1167    0.1075   0.09824   0.09092   0.08365
                   -6   0.08478   0.08032   0.07374   0.06729   0.06201   0.05713
                   -4   0.05623   0.05297   0.04972   0.04706   0.04524   0.04344
                   -2   0.04301   0.04111   0.03938   0.03787   0.03693   0.03601
                    0   0.03757   0.03583   0.03456   0.03366     0.033   0.03227
                    2    0.0381   0.03627   0.03496   0.03399   0.03323   0.03233
                    4   0.04131   0.03904   0.03763   0.03667   0.03597    0.0352
                    6   0.04619   0.04369    0.0422   0.04118   0.04043   0.03965
                    8   0.05276   0.05067   0.04923   0.04809   0.04721   0.04626
                   10   0.06227   0.06056   0.05904   0.05764    0.0565   0.05528
                   12    0.0747   0.07327    0.0716   0.06984   0.06837   0.06675
                   14    0.0893   0.08807   0.08615   0.08404   0.08225   0.08029
                   16    0.1108    0.1086    0.1055    0.1026    0.1003   0.09799
                   18    0.1363    0.1339    0.1307    0.1276    0.1252    0.1227
                   20    0.1706    0.1668    0.1613    0.1582    0.1563    0.1543
                   22    0.2015    0.2009    0.1979    0.1952    0.1931    0.1914
                   24    0.2293    0.2294    0.2293    0.2286    0.2277    0.2269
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
                     -8   -0.1706
                     -4   -0.1706
                      0   -0.1739
                      2    -0.171
                      4   -0.1681
                      6   -0.1605
                      8   -0.1529
                     10   -0.1408
                     12   -0.1324
                     14   -0.1302
                     16   -0.1357
                     18    -0.146
                     20   -0.1543
                     25   -0.1583
                     30   -0.1583
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2596
                     -4   -0.2596
                      0   -0.1681
                      2   -0.1219
                      4  -0.07577
                      6  -0.02943
                      8   0.01691
                     10   0.06303
                     12   0.09493
                     14    0.1036
                     16   0.08252
                     18   0.04347
                     20  0.008745
                     25  -0.01561
                     30  -0.01561
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.0462
                     -4    0.0462
                      0   0.06098
                      2   0.06823
                      4   0.07547
                      6   0.08253
                      8    0.0896
                     10   0.09641
                     12    0.1011
                     14    0.1024
                     16   0.09929
                     18   0.09352
                     20   0.08835
                     25   0.08464
                     30   0.08464
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.08156
                     -4   0.08156
                      0   0.07245
                      2   0.07424
                      4   0.07603
                      6   0.08414
                      8   0.09224
                     10    0.1064
                     12    0.1163
                     14    0.1189
                     16    0.1124
                     18    0.1004
                     20   0.09081
                     25   0.08655
                     30   0.08655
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
                     -8  0.004015
                     -4  0.004015
                      0  -0.03431
                      2  -0.05339
                      4  -0.07247
                      6  -0.09137
                      8   -0.1103
                     10   -0.1288
                     12   -0.1417
                     14   -0.1452
                     16   -0.1367
                     18    -0.121
                     20   -0.1069
                     25  -0.09701
                     30  -0.09701
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4998
                     -4   -0.4998
                      0   -0.5112
                      2   -0.5156
                      4     -0.52
                      6   -0.5232
                      8   -0.5264
                     10   -0.5282
                     12   -0.5295
                     14   -0.5299
                     16    -0.529
                     18   -0.5274
                     20   -0.5258
                     25   -0.5241
                     30   -0.5241
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06196
                     -4  -0.06196
                      0   -0.0104
                      2   0.01541
                      4   0.04121
                      6   0.06692
                      8   0.09262
                     10     0.118
                     12    0.1356
                     14    0.1403
                     16    0.1287
                     18    0.1072
                     20   0.08809
                     25   0.07458
                     30   0.07458
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.3433
                     -4    0.3433
                      0    0.3623
                      2    0.3731
                      4     0.384
                      6    0.3961
                      8    0.4082
                     10    0.4211
                     12    0.4301
                     14    0.4325
                     16    0.4266
                     18    0.4156
                     20     0.406
                     25    0.3997
                     30    0.3997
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
                  -90    0.3877    0.3877    0.3877    0.3877    0.3877    0.3877
                  -60    0.3357    0.3357    0.3357    0.3357    0.3357    0.3357
                  -40    0.2492    0.2492    0.2492    0.2492    0.2492    0.2492
                  -30    0.1938    0.1938    0.1938    0.1938    0.1938    0.1938
                  -16    0.1332    0.1471    0.1451    0.1367    0.1287    0.1185
                  -14    0.1144    0.1263    0.1253    0.1187    0.1121    0.1034
                  -12   0.09767    0.1074    0.1066    0.1008   0.09445   0.08493
                  -10   0.08105   0.08712   0.08414    0.0764   0.06906   0.06027
                   -8   0.05851   0.06066   0.05861   0.05534   0.05293   0.05144
                   -6   0.04562   0.04992   0.05226   0.05232   0.05155   0.04947
                   -4   0.04284   0.04284   0.04284   0.04284   0.04284   0.04284
                   -2   0.02739   0.02739   0.02739   0.02739   0.02739   0.02739
                    0   0.01193   0.01193   0.01193   0.01193   0.01193   0.01193
                    2 -0.003524 -0.003524 -0.003524 -0.003524 -0.003524 -0.003524
                    4  -0.01898  -0.01898  -0.01898  -0.01898  -0.01898  -0.01898
                    6  -0.03444  -0.03444  -0.03444  -0.03444  -0.03444  -0.03444
                    8  -0.04989  -0.04989  -0.04989  -0.04989  -0.04989  -0.04989
                   10  -0.05837   -0.0618  -0.06217  -0.06131  -0.06031  -0.05912
                   12  -0.06762  -0.07386   -0.0745  -0.07285  -0.07097   -0.0688
                   14   -0.0748  -0.08391  -0.08534  -0.08354  -0.08126  -0.07861
                   16   -0.0843  -0.09326  -0.09412  -0.09178  -0.08917  -0.08631
                   18  -0.09878   -0.1051   -0.1052   -0.1031   -0.1008  -0.09808
                   20   -0.1224   -0.1212   -0.1207   -0.1192   -0.1175   -0.1159
                   22   -0.1422   -0.1436   -0.1431     -0.14   -0.1388   -0.1382
                   24   -0.1573   -0.1578   -0.1577   -0.1572   -0.1566   -0.1558
                   30   -0.1938   -0.1938   -0.1938   -0.1938   -0.1938   -0.1938
                   40   -0.2492   -0.2492   -0.2492   -0.2492   -0.2492   -0.2492
                   60   -0.3357   -0.3357   -0.3357   -0.3357   -0.3357   -0.3357
                   90   -0.3877   -0.3877   -0.3877   -0.3877   -0.3877   -0.3877
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.826
                     -4    -1.826
                      0    -1.883
                      2    -1.906
                      4     -1.93
                      6    -1.949
                      8    -1.967
                     10    -1.981
                     12    -1.991
                     14    -1.994
                     16    -1.987
                     18    -1.975
                     20    -1.964
                     25    -1.954
                     30    -1.954
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.6154
                     -4   -0.6154
                      0   -0.6548
                      2   -0.6791
                      4   -0.7033
                      6   -0.7315
                      8   -0.7597
                     10   -0.7912
                     12    -0.813
                     14   -0.8189
                     16   -0.8045
                     18   -0.7778
                     20   -0.7547
                     25   -0.7399
                     30   -0.7399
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
                     -8   0.04511
                     -4   0.04093
                      0   0.02778
                      2   0.02326
                      4   0.02015
                      6   0.01842
                      8    0.0181
                     10   0.01917
                     12   0.02073
                     14   0.02127
                     16   0.02005
                     18   0.01855
                     20   0.01806
                     25   0.01818
                     30   0.01818
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1013
                     -4    0.1013
                      0   0.03083
                      2 -0.004482
                      4  -0.03979
                      6    -0.075
                      8   -0.1102
                     10    -0.145
                     12   -0.1691
                     14   -0.1756
                     16   -0.1597
                     18   -0.1303
                     20    -0.104
                     25  -0.08551
                     30  -0.08551
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01795
                     -4  -0.01795
                      0  -0.01807
                      2  -0.01782
                      4  -0.01757
                      6  -0.01716
                      8  -0.01675
                     10  -0.01421
                     12  -0.01246
                     14  -0.01198
                     16  -0.01314
                     18  -0.01529
                     20  -0.01682
                     25  -0.01704
                     30  -0.01704
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8 -0.002483
                     -4 -0.002483
                      0   -0.0028
                      2 -0.001433
                      4 -6.571e-05
                      6    0.0028
                      8  0.005666
                     10  0.009958
                     12   0.01293
                     14   0.01373
                     16   0.01177
                     18  0.008138
                     20  0.005161
                     25  0.003655
                     30  0.003655
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
