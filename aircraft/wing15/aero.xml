<?xml version="1.0"?>
<!--
  wing15 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 20% chord from 0.15 m, 0.799 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2030 m aft of the root leading edge (vortex-lattice neutral
  point 0.2190 m minus a 7% static margin of the 0.2281 m MAC).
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
              -16   -0.5979   -0.6207   -0.6343   -0.6411   -0.6457   -0.6485
              -14   -0.5523   -0.5762   -0.5926   -0.6022    -0.609   -0.6136
              -12   -0.5134   -0.5385   -0.5574   -0.5695   -0.5782   -0.5855
              -10   -0.4815   -0.5085   -0.5313   -0.5505   -0.5683   -0.5886
               -8   -0.4643   -0.4993   -0.5338    -0.561   -0.5806   -0.5985
               -6   -0.4697   -0.4948   -0.5107   -0.5103   -0.5087   -0.5064
               -4   -0.3763   -0.3763   -0.3763   -0.3763   -0.3763   -0.3763
               -2   -0.2169   -0.2169   -0.2169   -0.2169   -0.2169   -0.2169
                0  -0.05743  -0.05743  -0.05743  -0.05743  -0.05743  -0.05743
                2     0.102     0.102     0.102     0.102     0.102     0.102
                4    0.2615    0.2615    0.2615    0.2615    0.2615    0.2615
                6    0.4209    0.4209    0.4209    0.4209    0.4209    0.4209
                8    0.5803    0.5803    0.5803    0.5803    0.5803    0.5803
               10    0.7373    0.7387    0.7392    0.7394    0.7396    0.7397
               12     0.837    0.8453    0.8494    0.8517    0.8535    0.8558
               14    0.8556    0.8714    0.8794    0.8841    0.8876    0.8921
               16    0.7734    0.7956    0.8074    0.8144    0.8197    0.8267
               18    0.6416    0.6621    0.6732    0.6799     0.685    0.6918
               20    0.5323     0.546    0.5536    0.5582    0.5618    0.5666
               22    0.4644      0.47    0.4731    0.4751    0.4766    0.4786
               24    0.4575    0.4591    0.4601    0.4607    0.4611    0.4617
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
                 -8     1.542
                 -4     1.542
                  0     1.597
                  2     1.604
                  4     1.612
                  6     1.596
                  8     1.581
                 10     1.538
                 12     1.509
                 14     1.501
                 16      1.52
                 18     1.556
                 20     1.583
                 25     1.592
                 30     1.592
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
                     -8     4.947
                     -4     4.947
                      0     5.004
                      2     5.029
                      4     5.054
                      6     5.076
                      8     5.097
                     10     5.115
                     12     5.127
                     14     5.131
                     16     5.123
                     18     5.108
                     20     5.094
                     25     5.082
                     30     5.082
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
                  -16    0.2348    0.2328    0.2261    0.2184     0.212    0.2049
                  -14    0.2099    0.2074    0.2004    0.1926    0.1859    0.1784
                  -12    0.1839    0.1804    0.1729    0.1648    0.1581    0.1509
                  -10    0.1565     0.152     0.144    0.1353    0.1276    0.1188
                   -8    0.1275    0.1203      0.11   0.09989   0.09231   0.08485
                   -6   0.08933   0.08344   0.07554    0.0682   0.06276   0.05765
                   -4   0.05793   0.05405   0.05016   0.04743   0.04545   0.04368
                   -2   0.04362   0.04145   0.03957   0.03805   0.03699   0.03603
                    0   0.03764   0.03588   0.03455   0.03369   0.03302   0.03225
                    2     0.038   0.03619   0.03491   0.03396    0.0332   0.03231
                    4   0.04125   0.03899   0.03758   0.03664   0.03596   0.03519
                    6   0.04624   0.04372   0.04222    0.0412   0.04046   0.03968
                    8   0.05306   0.05089    0.0494   0.04824   0.04736   0.04641
                   10   0.06298   0.06108   0.05944   0.05799   0.05684    0.0556
                   12   0.07591   0.07418   0.07227   0.07042    0.0689   0.06723
                   14    0.0912   0.08947   0.08717   0.08487     0.083   0.08099
                   16    0.1133    0.1104    0.1068    0.1036    0.1012   0.09879
                   18    0.1387    0.1353    0.1317    0.1284    0.1259    0.1234
                   20    0.1733    0.1687    0.1628    0.1588    0.1567    0.1547
                   22    0.2022    0.2018    0.1986    0.1956    0.1936    0.1917
                   24    0.2295    0.2296    0.2294    0.2288    0.2278     0.227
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
                     -8   -0.1777
                     -4   -0.1777
                      0   -0.1774
                      2   -0.1735
                      4   -0.1696
                      6   -0.1618
                      8   -0.1539
                     10   -0.1422
                     12    -0.134
                     14   -0.1318
                     16   -0.1371
                     18   -0.1471
                     20   -0.1553
                     25   -0.1594
                     30   -0.1594
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2954
                     -4   -0.2954
                      0   -0.1986
                      2   -0.1498
                      4   -0.1009
                      6  -0.05175
                      8 -0.002624
                     10   0.04634
                     12   0.08028
                     14   0.08954
                     16   0.06735
                     18   0.02599
                     20  -0.01086
                     25  -0.03676
                     30  -0.03676
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.03877
                     -4   0.03877
                      0   0.05574
                      2   0.06409
                      4   0.07244
                      6   0.08061
                      8   0.08878
                     10   0.09671
                     12    0.1022
                     14    0.1037
                     16    0.1001
                     18   0.09341
                     20   0.08741
                     25    0.0831
                     30    0.0831
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1635
                     -4    0.1635
                      0   0.05053
                      2 -0.003878
                      4  -0.05829
                      6   -0.1095
                      8   -0.1608
                     10   -0.2077
                     12   -0.2402
                     14   -0.2491
                     16   -0.2278
                     18   -0.1882
                     20   -0.1522
                     25   -0.1252
                     30   -0.1252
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
                     -8  0.008143
                     -4  0.008143
                      0  -0.03142
                      2  -0.05112
                      4  -0.07083
                      6  -0.09036
                      8   -0.1099
                     10   -0.1291
                     12   -0.1424
                     14    -0.146
                     16   -0.1373
                     18   -0.1211
                     20   -0.1066
                     25  -0.09632
                     30  -0.09632
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4984
                     -4   -0.4984
                      0   -0.5137
                      2   -0.5201
                      4   -0.5265
                      6   -0.5317
                      8   -0.5368
                     10   -0.5406
                     12   -0.5432
                     14   -0.5439
                     16   -0.5422
                     18    -0.539
                     20   -0.5359
                     25   -0.5332
                     30   -0.5332
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06473
                     -4  -0.06473
                      0  -0.01303
                      2   0.01285
                      4   0.03874
                      6   0.06452
                      8   0.09031
                     10    0.1158
                     12    0.1335
                     14    0.1383
                     16    0.1267
                     18    0.1052
                     20   0.08599
                     25   0.07239
                     30   0.07239
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.3278
                     -4    0.3278
                      0    0.3534
                      2    0.3572
                      4    0.3609
                      6    0.3555
                      8    0.3501
                     10    0.3357
                     12    0.3257
                     14     0.323
                     16    0.3295
                     18    0.3417
                     20     0.351
                     25    0.3539
                     30    0.3539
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
                  -90    0.3496    0.3496    0.3496    0.3496    0.3496    0.3496
                  -60    0.3028    0.3028    0.3028    0.3028    0.3028    0.3028
                  -40    0.2247    0.2247    0.2247    0.2247    0.2247    0.2247
                  -30    0.1748    0.1748    0.1748    0.1748    0.1748    0.1748
                  -16    0.1296    0.1382    0.1323     0.122     0.113    0.1025
                  -14    0.1098    0.1174    0.1131    0.1049    0.0974    0.0884
                  -12   0.09256   0.09865   0.09524   0.08813    0.0812   0.07178
                  -10   0.07597   0.07939   0.07465   0.06551   0.05689    0.0469
                   -8    0.0539   0.05248   0.04685   0.04156   0.03789   0.03414
                   -6   0.03388    0.0364   0.03824   0.03769   0.03672   0.03498
                   -4   0.03216   0.03216   0.03216   0.03216   0.03216   0.03216
                   -2   0.02168   0.02168   0.02168   0.02168   0.02168   0.02168
                    0    0.0112    0.0112    0.0112    0.0112    0.0112    0.0112
                    2 0.0007187 0.0007187 0.0007187 0.0007187 0.0007187 0.0007187
                    4 -0.009762 -0.009762 -0.009762 -0.009762 -0.009762 -0.009762
                    6  -0.02024  -0.02024  -0.02024  -0.02024  -0.02024  -0.02024
                    8  -0.03072  -0.03072  -0.03072  -0.03072  -0.03072  -0.03072
                   10  -0.03636  -0.03916  -0.03916  -0.03821  -0.03722  -0.03608
                   12  -0.04274  -0.04775  -0.04769  -0.04588  -0.04403  -0.04194
                   14  -0.04737   -0.0545  -0.05472   -0.0525  -0.05022  -0.04768
                   16  -0.05767  -0.06425  -0.06366  -0.06061  -0.05772  -0.05462
                   18  -0.07455  -0.07952  -0.07851  -0.07603  -0.07352  -0.07053
                   20   -0.1066   -0.1029  -0.09936  -0.09761  -0.09567  -0.09386
                   22    -0.128   -0.1287    -0.127   -0.1235   -0.1217   -0.1208
                   24   -0.1419   -0.1423    -0.142   -0.1413   -0.1405   -0.1397
                   30   -0.1748   -0.1748   -0.1748   -0.1748   -0.1748   -0.1748
                   40   -0.2247   -0.2247   -0.2247   -0.2247   -0.2247   -0.2247
                   60   -0.3028   -0.3028   -0.3028   -0.3028   -0.3028   -0.3028
                   90   -0.3496   -0.3496   -0.3496   -0.3496   -0.3496   -0.3496
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.645
                     -4    -1.645
                      0    -1.707
                      2    -1.734
                      4     -1.76
                      6    -1.783
                      8    -1.805
                     10    -1.823
                     12    -1.836
                     14    -1.839
                     16    -1.831
                     18    -1.816
                     20    -1.802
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
                     -8   -0.5442
                     -4   -0.5442
                      0   -0.5899
                      2   -0.5993
                      4   -0.6086
                      6   -0.6043
                      8   -0.5999
                     10    -0.582
                     12   -0.5696
                     14   -0.5663
                     16   -0.5744
                     18   -0.5895
                     20   -0.6007
                     25    -0.603
                     30    -0.603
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
                     -8   0.04885
                     -4   0.04485
                      0   0.02882
                      2   0.02286
                      4   0.01832
                      6   0.01516
                      8   0.01342
                     10   0.01309
                     12   0.01368
                     14   0.01396
                     16   0.01338
                     18   0.01305
                     20   0.01361
                     25   0.01448
                     30   0.01448
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1177
                     -4    0.1177
                      0   0.03799
                      2 -0.001941
                      4  -0.04188
                      6  -0.08171
                      8   -0.1215
                     10   -0.1609
                     12   -0.1883
                     14   -0.1957
                     16   -0.1778
                     18   -0.1446
                     20   -0.1149
                     25  -0.09386
                     30  -0.09386
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.02288
                     -4  -0.02288
                      0  -0.02138
                      2  -0.02023
                      4  -0.01908
                      6  -0.01778
                      8  -0.01648
                     10   -0.0128
                     12  -0.01025
                     14 -0.009558
                     16  -0.01123
                     18  -0.01433
                     20   -0.0167
                     25  -0.01738
                     30  -0.01738
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06886
                     -4  -0.06886
                      0  -0.01275
                      2   0.00581
                      4   0.02437
                      6   0.03308
                      8   0.04179
                     10   0.04049
                     12   0.03958
                     14   0.03933
                     16   0.03993
                     18   0.04103
                     20   0.04033
                     25   0.03574
                     30   0.03574
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
