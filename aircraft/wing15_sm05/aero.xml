<?xml version="1.0"?>
<!--
  wing15_sm05 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 20% chord from 0.15 m, 0.799 kg (3S1P), margin 5%.
  Moment reference = CG at x 0.2071 m aft of the root leading edge (vortex-lattice neutral
  point 0.2186 m minus a 5% static margin of the 0.2281 m MAC).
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
                     -8      4.75
                     -4      4.75
                      0     4.799
                      2     4.817
                      4     4.836
                      6     4.848
                      8      4.86
                     10     4.865
                     12     4.868
                     14     4.869
                     16     4.867
                     18     4.863
                     20     4.858
                     25     4.851
                     30     4.851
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
                     -8   0.03544
                     -4   0.03544
                      0   0.05224
                      2   0.06052
                      4   0.06879
                      6   0.07689
                      8     0.085
                     10   0.09287
                     12   0.09834
                     14   0.09983
                     16   0.09627
                     18   0.08961
                     20   0.08363
                     25   0.07934
                     30   0.07934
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
                     -8  -0.06033
                     -4  -0.06033
                      0  -0.01186
                      2    0.0124
                      4   0.03666
                      6   0.06083
                      8     0.085
                     10    0.1089
                     12    0.1255
                     14      0.13
                     16    0.1192
                     18   0.09897
                     20   0.08092
                     25   0.06812
                     30   0.06812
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
                  -90     0.328     0.328     0.328     0.328     0.328     0.328
                  -60    0.2841    0.2841    0.2841    0.2841    0.2841    0.2841
                  -40    0.2109    0.2109    0.2109    0.2109    0.2109    0.2109
                  -30     0.164     0.164     0.164     0.164     0.164     0.164
                  -16    0.1007    0.1135    0.1109    0.1023   0.09407   0.08387
                  -14   0.08447   0.09529   0.09361   0.08665    0.0798    0.0709
                  -12   0.07005   0.07863   0.07713   0.07084   0.06403   0.05415
                  -10   0.05534   0.06019   0.05623   0.04762   0.03949   0.02981
                   -8   0.03389   0.03457   0.03116    0.0268    0.0235   0.02149
                   -6   0.02164   0.02503   0.02691   0.02689   0.02622   0.02428
                   -4   0.02429   0.02429   0.02429   0.02429   0.02429   0.02429
                   -2   0.01697   0.01697   0.01697   0.01697   0.01697   0.01697
                    0  0.009638  0.009638  0.009638  0.009638  0.009638  0.009638
                    2   0.00231   0.00231   0.00231   0.00231   0.00231   0.00231
                    4 -0.005018 -0.005018 -0.005018 -0.005018 -0.005018 -0.005018
                    6  -0.01235  -0.01235  -0.01235  -0.01235  -0.01235  -0.01235
                    8  -0.01967  -0.01967  -0.01967  -0.01967  -0.01967  -0.01967
                   10  -0.02096  -0.02429  -0.02473  -0.02401  -0.02313  -0.02209
                   12   -0.0234   -0.0294  -0.03008  -0.02862  -0.02693  -0.02497
                   14  -0.02505   -0.0337  -0.03504  -0.03328  -0.03109  -0.02855
                   16  -0.03541  -0.04356  -0.04421  -0.04176    -0.039  -0.03583
                   18  -0.05856  -0.06346  -0.06293  -0.06048  -0.05791  -0.05484
                   20  -0.09317  -0.09046  -0.08837  -0.08589   -0.0837  -0.08161
                   22   -0.1177   -0.1188   -0.1176    -0.114   -0.1123   -0.1112
                   24   -0.1324   -0.1329   -0.1328   -0.1322   -0.1314   -0.1305
                   30    -0.164    -0.164    -0.164    -0.164    -0.164    -0.164
                   40   -0.2109   -0.2109   -0.2109   -0.2109   -0.2109   -0.2109
                   60   -0.2841   -0.2841   -0.2841   -0.2841   -0.2841   -0.2841
                   90    -0.328    -0.328    -0.328    -0.328    -0.328    -0.328
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.561
                     -4    -1.561
                      0    -1.614
                      2    -1.637
                      4    -1.659
                      6    -1.678
                      8    -1.696
                     10    -1.711
                     12    -1.721
                     14    -1.724
                     16    -1.717
                     18    -1.705
                     20    -1.693
                     25    -1.683
                     30    -1.683
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5478
                     -4   -0.5478
                      0   -0.5734
                      2   -0.5826
                      4   -0.5919
                      6   -0.5974
                      8   -0.6029
                     10   -0.6045
                     12   -0.6057
                     14    -0.606
                     16   -0.6053
                     18   -0.6039
                     20    -0.602
                     25    -0.599
                     30    -0.599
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
                     -8   0.04286
                     -4   0.03866
                      0   0.02547
                      2   0.02093
                      4   0.01781
                      6   0.01606
                      8   0.01573
                     10   0.01678
                     12   0.01834
                     14   0.01889
                     16   0.01767
                     18   0.01617
                     20   0.01568
                     25   0.01581
                     30   0.01581
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8     0.101
                     -4     0.101
                      0   0.03095
                      2 -0.004152
                      4  -0.03925
                      6  -0.07426
                      8   -0.1093
                     10   -0.1439
                     12   -0.1679
                     14   -0.1745
                     16   -0.1588
                     18   -0.1295
                     20   -0.1034
                     25  -0.08483
                     30  -0.08483
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01667
                     -4  -0.01667
                      0  -0.01677
                      2  -0.01652
                      4  -0.01627
                      6  -0.01586
                      8  -0.01545
                     10  -0.01293
                     12  -0.01118
                     14   -0.0107
                     16  -0.01184
                     18  -0.01397
                     20  -0.01552
                     25  -0.01574
                     30  -0.01574
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.02053
                     -4  -0.02053
                      0 -0.007879
                      2  -0.00144
                      4  0.004999
                      6   0.01142
                      8   0.01785
                     10   0.02412
                     12   0.02847
                     14   0.02966
                     16   0.02682
                     18   0.02152
                     20   0.01676
                     25   0.01336
                     30   0.01336
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
