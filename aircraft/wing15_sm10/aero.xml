<?xml version="1.0"?>
<!--
  wing15_sm10 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 20% chord from 0.15 m, 0.799 kg (3S1P), margin 10%.
  Moment reference = CG at x 0.1957 m aft of the root leading edge (vortex-lattice neutral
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
                     -8     5.204
                     -4     5.204
                      0     5.255
                      2     5.276
                      4     5.297
                      6     5.312
                      8     5.328
                     10     5.338
                     12     5.346
                     14     5.348
                     16     5.343
                     18     5.334
                     20     5.325
                     25     5.317
                     30     5.317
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
                     -8   0.03785
                     -4   0.03785
                      0   0.05469
                      2   0.06298
                      4   0.07126
                      6   0.07937
                      8   0.08749
                     10   0.09536
                     12    0.1008
                     14    0.1023
                     16   0.09875
                     18   0.09209
                     20   0.08612
                     25   0.08182
                     30   0.08182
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
                     -8  -0.06024
                     -4  -0.06024
                      0  -0.01133
                      2   0.01315
                      4   0.03763
                      6   0.06202
                      8   0.08641
                     10    0.1105
                     12    0.1272
                     14    0.1318
                     16    0.1209
                     18    0.1005
                     20   0.08229
                     25   0.06938
                     30   0.06938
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
                  -90     0.388     0.388     0.388     0.388     0.388     0.388
                  -60     0.336     0.336     0.336     0.336     0.336     0.336
                  -40    0.2494    0.2494    0.2494    0.2494    0.2494    0.2494
                  -30     0.194     0.194     0.194     0.194     0.194     0.194
                  -16    0.1321    0.1459     0.144    0.1356    0.1276    0.1174
                  -14    0.1134    0.1254    0.1244    0.1178    0.1112    0.1025
                  -12   0.09694    0.1067    0.1059    0.1001   0.09372   0.08416
                  -10    0.0805   0.08656   0.08358   0.07583   0.06852   0.05974
                   -8   0.05816   0.06035   0.05832   0.05511   0.05272   0.05132
                   -6   0.04558   0.04992   0.05226    0.0523   0.05152   0.04944
                   -4   0.04299   0.04299   0.04299   0.04299   0.04299   0.04299
                   -2   0.02771   0.02771   0.02771   0.02771   0.02771   0.02771
                    0   0.01242   0.01242   0.01242   0.01242   0.01242   0.01242
                    2  -0.00286  -0.00286  -0.00286  -0.00286  -0.00286  -0.00286
                    4  -0.01814  -0.01814  -0.01814  -0.01814  -0.01814  -0.01814
                    6  -0.03343  -0.03343  -0.03343  -0.03343  -0.03343  -0.03343
                    8  -0.04871  -0.04871  -0.04871  -0.04871  -0.04871  -0.04871
                   10  -0.05701  -0.06044  -0.06081  -0.05995  -0.05895  -0.05777
                   12  -0.06609  -0.07233  -0.07296  -0.07132  -0.06943  -0.06726
                   14  -0.07312  -0.08222  -0.08365  -0.08185  -0.07957  -0.07691
                   16   -0.0827  -0.09166  -0.09251  -0.09015  -0.08753  -0.08466
                   18  -0.09761   -0.1039    -0.104   -0.1019  -0.09951  -0.09681
                   20   -0.1216   -0.1203     -0.12   -0.1185   -0.1168   -0.1151
                   22    -0.142   -0.1434   -0.1428   -0.1398   -0.1386   -0.1379
                   24   -0.1573   -0.1579   -0.1577   -0.1572   -0.1566   -0.1558
                   30    -0.194    -0.194    -0.194    -0.194    -0.194    -0.194
                   40   -0.2494   -0.2494   -0.2494   -0.2494   -0.2494   -0.2494
                   60    -0.336    -0.336    -0.336    -0.336    -0.336    -0.336
                   90    -0.388    -0.388    -0.388    -0.388    -0.388    -0.388
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.838
                     -4    -1.838
                      0    -1.898
                      2    -1.923
                      4    -1.948
                      6    -1.969
                      8     -1.99
                     10    -2.005
                     12    -2.016
                     14    -2.019
                     16    -2.012
                     18    -1.999
                     20    -1.986
                     25    -1.975
                     30    -1.975
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.6274
                     -4   -0.6274
                      0   -0.6547
                      2   -0.6643
                      4   -0.6739
                      6   -0.6793
                      8   -0.6847
                     10   -0.6857
                     12   -0.6865
                     14   -0.6867
                     16   -0.6862
                     18   -0.6853
                     20   -0.6838
                     25   -0.6809
                     30   -0.6809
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
                     -8   0.04405
                     -4   0.03986
                      0   0.02669
                      2   0.02216
                      4   0.01904
                      6   0.01729
                      8   0.01696
                     10   0.01801
                     12   0.01956
                     14   0.02011
                     16    0.0189
                     18    0.0174
                     20   0.01692
                     25   0.01704
                     30   0.01704
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1031
                     -4    0.1031
                      0   0.03231
                      2 -0.003165
                      4  -0.03864
                      6  -0.07401
                      8   -0.1094
                     10   -0.1444
                     12   -0.1687
                     14   -0.1753
                     16   -0.1595
                     18   -0.1299
                     20   -0.1034
                     25  -0.08469
                     30  -0.08469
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
                      0  -0.01808
                      2  -0.01783
                      4  -0.01758
                      6  -0.01717
                      8  -0.01676
                     10  -0.01422
                     12  -0.01246
                     14  -0.01197
                     16  -0.01312
                     18  -0.01527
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
                     -8   -0.0213
                     -4   -0.0213
                      0 -0.008477
                      2 -0.001952
                      4  0.004573
                      6   0.01108
                      8   0.01759
                     10   0.02394
                     12   0.02835
                     14   0.02955
                     16   0.02668
                     18   0.02131
                     20   0.01649
                     25   0.01305
                     30   0.01305
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
