<?xml version="1.0"?>
<!--
  wing15 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 20% chord from 0.15 m, 0.799 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2026 m aft of the root leading edge (vortex-lattice neutral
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
              -16   -0.5998   -0.6219   -0.6338   -0.6403   -0.6453   -0.6479
              -14   -0.5567   -0.5792   -0.5933   -0.6024   -0.6093   -0.6136
              -12   -0.5201   -0.5433   -0.5594   -0.5707   -0.5799   -0.5877
              -10   -0.4908   -0.5156   -0.5363   -0.5551   -0.5728   -0.5925
               -8   -0.4783   -0.5094   -0.5386   -0.5629   -0.5821   -0.5951
               -6   -0.4772   -0.4964    -0.506   -0.5075   -0.5059   -0.5034
               -4   -0.3739   -0.3739   -0.3739   -0.3739   -0.3739   -0.3739
               -2   -0.2148   -0.2148   -0.2148   -0.2148   -0.2148   -0.2148
                0  -0.05571  -0.05571  -0.05571  -0.05571  -0.05571  -0.05571
                2    0.1034    0.1034    0.1034    0.1034    0.1034    0.1034
                4    0.2625    0.2625    0.2625    0.2625    0.2625    0.2625
                6    0.4216    0.4216    0.4216    0.4216    0.4216    0.4216
                8    0.5807    0.5807    0.5807    0.5807    0.5807    0.5807
               10    0.7373    0.7387    0.7392    0.7395    0.7396    0.7397
               12     0.837    0.8452    0.8493    0.8517    0.8534    0.8557
               14    0.8556    0.8714    0.8795    0.8841    0.8876    0.8921
               16    0.7736    0.7959    0.8076    0.8147      0.82     0.827
               18    0.6419    0.6624    0.6735    0.6802    0.6853    0.6922
               20    0.5325    0.5462    0.5538    0.5585    0.5621    0.5668
               22    0.4645    0.4701    0.4732    0.4752    0.4767    0.4787
               24    0.4575    0.4592    0.4601    0.4607    0.4612    0.4618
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
                 -8     1.593
                 -4     1.593
                  0     1.627
                  2     1.635
                  4     1.644
                  6     1.643
                  8     1.642
                 10     1.633
                 12     1.626
                 14     1.625
                 16     1.629
                 18     1.637
                 20     1.642
                 25     1.643
                 30     1.643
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
                     -8     4.931
                     -4     4.931
                      0     4.981
                      2     5.001
                      4      5.02
                      6     5.034
                      8     5.047
                     10     5.054
                     12     5.059
                     14     5.061
                     16     5.057
                     18     5.051
                     20     5.045
                     25     5.038
                     30     5.038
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
                  -16     0.229    0.2285     0.223     0.216    0.2098    0.2029
                  -14    0.2045    0.2033    0.1974    0.1902    0.1837    0.1765
                  -12    0.1787    0.1765    0.1701    0.1626    0.1561    0.1489
                  -10    0.1518    0.1483    0.1411    0.1327    0.1253    0.1167
                   -8    0.1224    0.1165    0.1073   0.09803   0.09072   0.08348
                   -6   0.08461   0.08017    0.0736   0.06713   0.06187   0.05704
                   -4   0.05617   0.05291   0.04967   0.04702    0.0452    0.0434
                   -2   0.04299   0.04109   0.03936   0.03785   0.03691   0.03599
                    0   0.03757   0.03582   0.03455   0.03366     0.033   0.03227
                    2    0.0381   0.03627   0.03496   0.03399   0.03323   0.03233
                    4    0.0413   0.03904   0.03762   0.03667   0.03597    0.0352
                    6   0.04618   0.04368   0.04219   0.04116   0.04042   0.03964
                    8   0.05274   0.05064    0.0492   0.04806   0.04718   0.04624
                   10   0.06223   0.06051   0.05899   0.05759   0.05645   0.05524
                   12   0.07462   0.07319   0.07152   0.06976    0.0683   0.06668
                   14   0.08919   0.08795   0.08604   0.08393   0.08214   0.08019
                   16    0.1106    0.1084    0.1054    0.1024    0.1002   0.09786
                   18    0.1362    0.1337    0.1306    0.1275    0.1251    0.1226
                   20    0.1704    0.1666    0.1612    0.1581    0.1561    0.1542
                   22    0.2015    0.2008    0.1979    0.1951    0.1931    0.1914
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
                     -8   -0.1529
                     -4   -0.1529
                      0   -0.1606
                      2     -0.16
                      4   -0.1595
                      6   -0.1543
                      8   -0.1492
                     10   -0.1395
                     12   -0.1327
                     14   -0.1309
                     16   -0.1353
                     18   -0.1435
                     20     -0.15
                     25   -0.1528
                     30   -0.1528
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -0.274
                     -4    -0.274
                      0   -0.1781
                      2   -0.1297
                      4  -0.08129
                      6  -0.03271
                      8   0.01588
                     10   0.06426
                     12   0.09784
                     14     0.107
                     16   0.08513
                     18   0.04419
                     20  0.007676
                     25  -0.01805
                     30  -0.01805
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.0364
                     -4    0.0364
                      0   0.05322
                      2    0.0615
                      4   0.06978
                      6   0.07789
                      8     0.086
                     10   0.09387
                     12   0.09933
                     14    0.1008
                     16   0.09726
                     18    0.0906
                     20   0.08463
                     25   0.08033
                     30   0.08033
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1015
                     -4    0.1015
                      0   0.07866
                      2   0.06728
                      4    0.0559
                      6    0.0448
                      8   0.03371
                     10   0.02314
                     12    0.0158
                     14   0.01379
                     16   0.01858
                     18   0.02752
                     20   0.03558
                     25   0.04146
                     30   0.04146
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
                     -8 -0.005931
                     -4 -0.005931
                      0  -0.03511
                      2  -0.04961
                      4  -0.06411
                      6  -0.07846
                      8   -0.0928
                     10   -0.1069
                     12   -0.1166
                     14   -0.1193
                     16   -0.1129
                     18    -0.101
                     20  -0.09038
                     25  -0.08279
                     30  -0.08279
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4957
                     -4   -0.4957
                      0     -0.51
                      2    -0.516
                      4   -0.5219
                      6   -0.5266
                      8   -0.5313
                     10   -0.5346
                     12    -0.537
                     14   -0.5376
                     16   -0.5361
                     18   -0.5332
                     20   -0.5305
                     25    -0.528
                     30    -0.528
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06029
                     -4  -0.06029
                      0  -0.01165
                      2    0.0127
                      4   0.03705
                      6    0.0613
                      8   0.08556
                     10    0.1095
                     12    0.1262
                     14    0.1307
                     16    0.1199
                     18   0.09959
                     20   0.08147
                     25   0.06862
                     30   0.06862
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.3496
                     -4    0.3496
                      0    0.3628
                      2    0.3669
                      4     0.371
                      6    0.3725
                      8    0.3741
                     10     0.373
                     12    0.3723
                     14    0.3721
                     16    0.3725
                     18    0.3735
                     20    0.3738
                     25     0.373
                     30     0.373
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
                  -90     0.352     0.352     0.352     0.352     0.352     0.352
                  -60    0.3049    0.3049    0.3049    0.3049    0.3049    0.3049
                  -40    0.2263    0.2263    0.2263    0.2263    0.2263    0.2263
                  -30     0.176     0.176     0.176     0.176     0.176     0.176
                  -16    0.1132    0.1264    0.1241    0.1156    0.1075   0.09729
                  -14   0.09606    0.1073    0.1059   0.09911   0.09237   0.08353
                  -12   0.08081   0.08984   0.08864   0.08255   0.07591   0.06616
                  -10    0.0654   0.07074   0.06717   0.05891    0.0511   0.04178
                   -8    0.0436   0.04489   0.04202   0.03813   0.03519   0.03342
                   -6   0.03122   0.03499   0.03705   0.03705   0.03634   0.03434
                   -4   0.03177   0.03177   0.03177   0.03177   0.03177   0.03177
                   -2   0.02126   0.02126   0.02126   0.02126   0.02126   0.02126
                    0   0.01075   0.01075   0.01075   0.01075   0.01075   0.01075
                    2 0.0002424 0.0002424 0.0002424 0.0002424 0.0002424 0.0002424
                    4  -0.01027  -0.01027  -0.01027  -0.01027  -0.01027  -0.01027
                    6  -0.02078  -0.02078  -0.02078  -0.02078  -0.02078  -0.02078
                    8  -0.03129  -0.03129  -0.03129  -0.03129  -0.03129  -0.03129
                   10  -0.03538  -0.03875  -0.03916  -0.03839  -0.03746  -0.03636
                   12  -0.04048  -0.04657  -0.04723   -0.0457  -0.04393  -0.04189
                   14  -0.04428  -0.05311  -0.05449  -0.05271  -0.05048  -0.04789
                   16  -0.05433   -0.0628  -0.06353  -0.06112  -0.05842  -0.05536
                   18  -0.07418  -0.07962  -0.07937  -0.07703  -0.07455  -0.07163
                   20   -0.1045   -0.1024    -0.101  -0.09893  -0.09693  -0.09503
                   22   -0.1274   -0.1286   -0.1277   -0.1243   -0.1228   -0.1219
                   24   -0.1424   -0.1429   -0.1427   -0.1422   -0.1415   -0.1406
                   30    -0.176    -0.176    -0.176    -0.176    -0.176    -0.176
                   40   -0.2263   -0.2263   -0.2263   -0.2263   -0.2263   -0.2263
                   60   -0.3049   -0.3049   -0.3049   -0.3049   -0.3049   -0.3049
                   90    -0.352    -0.352    -0.352    -0.352    -0.352    -0.352
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.666
                     -4    -1.666
                      0    -1.722
                      2    -1.746
                      4    -1.769
                      6    -1.789
                      8    -1.808
                     10    -1.823
                     12    -1.834
                     14    -1.836
                     16     -1.83
                     18    -1.817
                     20    -1.805
                     25    -1.795
                     30    -1.795
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5796
                     -4   -0.5796
                      0   -0.6059
                      2   -0.6153
                      4   -0.6247
                      6   -0.6302
                      8   -0.6356
                     10    -0.637
                     12    -0.638
                     14   -0.6383
                     16   -0.6376
                     18   -0.6364
                     20   -0.6347
                     25   -0.6318
                     30   -0.6318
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
                     -8   0.04333
                     -4   0.03914
                      0   0.02596
                      2   0.02142
                      4    0.0183
                      6   0.01655
                      8   0.01622
                     10   0.01727
                     12   0.01883
                     14   0.01938
                     16   0.01816
                     18   0.01667
                     20   0.01618
                     25    0.0163
                     30    0.0163
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1018
                     -4    0.1018
                      0   0.03149
                      2 -0.003757
                      4  -0.03901
                      6  -0.07416
                      8   -0.1093
                     10   -0.1441
                     12   -0.1682
                     14   -0.1748
                     16   -0.1591
                     18   -0.1297
                     20   -0.1034
                     25  -0.08477
                     30  -0.08477
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01717
                     -4  -0.01717
                      0  -0.01729
                      2  -0.01704
                      4  -0.01678
                      6  -0.01638
                      8  -0.01597
                     10  -0.01344
                     12  -0.01168
                     14   -0.0112
                     16  -0.01235
                     18  -0.01449
                     20  -0.01603
                     25  -0.01625
                     30  -0.01625
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.02084
                     -4  -0.02084
                      0 -0.008118
                      2 -0.001645
                      4  0.004828
                      6   0.01129
                      8   0.01775
                     10   0.02405
                     12   0.02842
                     14   0.02962
                     16   0.02676
                     18   0.02143
                     20   0.01666
                     25   0.01324
                     30   0.01324
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
