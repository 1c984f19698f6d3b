<?xml version="1.0"?>
<!--
  wing15_ellarge aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 25% chord from 0.1 m, 0.799 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2028 m aft of the root leading edge (vortex-lattice neutral
  point 0.2188 m minus a 7% static margin of the 0.2281 m MAC).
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
              -16   -0.6016   -0.6225   -0.6335   -0.6401   -0.6459   -0.6491
              -14   -0.5583   -0.5793   -0.5926   -0.6018   -0.6096   -0.6144
              -12   -0.5216   -0.5429   -0.5582   -0.5697   -0.5795   -0.5872
              -10   -0.4919   -0.5144   -0.5338   -0.5525   -0.5709   -0.5919
               -8   -0.4791   -0.5078   -0.5368   -0.5626   -0.5825   -0.5981
               -6   -0.4821   -0.5002   -0.5078   -0.5094   -0.5082   -0.5056
               -4   -0.3753   -0.3753   -0.3753   -0.3753   -0.3753   -0.3753
               -2   -0.2157   -0.2157   -0.2157   -0.2157   -0.2157   -0.2157
                0  -0.05612  -0.05612  -0.05612  -0.05612  -0.05612  -0.05612
                2    0.1035    0.1035    0.1035    0.1035    0.1035    0.1035
                4     0.263     0.263     0.263     0.263     0.263     0.263
                6    0.4226    0.4226    0.4226    0.4226    0.4226    0.4226
                8    0.5822    0.5822    0.5822    0.5822    0.5822    0.5822
               10     0.739    0.7405     0.741    0.7413    0.7415    0.7416
               12    0.8378    0.8461    0.8502    0.8527    0.8544    0.8567
               14    0.8551    0.8711    0.8792    0.8839    0.8874     0.892
               16    0.7717     0.794    0.8058    0.8128    0.8182    0.8252
               18    0.6398    0.6602    0.6712    0.6779     0.683    0.6898
               20     0.531    0.5446    0.5521    0.5567    0.5602     0.565
               22    0.4639    0.4694    0.4725    0.4744    0.4759    0.4779
               24    0.4573    0.4589    0.4599    0.4604    0.4609    0.4615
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
                 -8     2.081
                 -4     2.081
                  0     2.145
                  2     2.172
                  4       2.2
                  6     2.224
                  8     2.249
                 10      2.27
                 12     2.285
                 14     2.289
                 16     2.279
                 18     2.261
                 20     2.244
                 25     2.232
                 30     2.232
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
                     -8     4.966
                     -4     4.966
                      0     5.011
                      2     5.028
                      4     5.044
                      6     5.056
                      8     5.067
                     10     5.072
                     12     5.075
                     14     5.076
                     16     5.074
                     18     5.069
                     20     5.065
                     25     5.059
                     30     5.059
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
                  -16    0.2293    0.2296    0.2241     0.217    0.2107    0.2038
                  -14    0.2048    0.2043    0.1986    0.1911    0.1846    0.1773
                  -12     0.179    0.1775    0.1711    0.1634    0.1569    0.1498
                  -10     0.152    0.1492    0.1422    0.1338    0.1263    0.1176
                   -8    0.1227    0.1174    0.1081   0.09852   0.09113   0.08389
                   -6   0.08464   0.08084   0.07411   0.06742   0.06197    0.0568
                   -4   0.05596   0.05294   0.04979   0.04708   0.04524   0.04345
                   -2   0.04289   0.04117   0.03943   0.03786   0.03688   0.03599
                    0   0.03758   0.03582   0.03455   0.03367   0.03299   0.03227
                    2   0.03811   0.03626   0.03495   0.03398   0.03322   0.03231
                    4   0.04136   0.03907   0.03764   0.03668   0.03598   0.03521
                    6   0.04623   0.04373   0.04224   0.04121   0.04047   0.03968
                    8   0.05282   0.05074   0.04931   0.04816   0.04727   0.04633
                   10   0.06236   0.06071   0.05919   0.05777   0.05662    0.0554
                   12   0.07484   0.07351   0.07183   0.07005   0.06856   0.06693
                   14   0.08949   0.08844   0.08652   0.08434   0.08251   0.08053
                   16     0.111    0.1091     0.106     0.103    0.1007   0.09834
                   18    0.1366    0.1342    0.1311     0.128    0.1256    0.1231
                   20    0.1704    0.1675    0.1621    0.1585    0.1565    0.1546
                   22    0.2015    0.2009     0.198    0.1955    0.1935    0.1916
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
                     -8     -0.17
                     -4     -0.17
                      0   -0.1734
                      2   -0.1705
                      4   -0.1676
                      6     -0.16
                      8   -0.1523
                     10   -0.1401
                     12   -0.1317
                     14   -0.1295
                     16   -0.1352
                     18   -0.1455
                     20   -0.1538
                     25   -0.1577
                     30   -0.1577
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2603
                     -4   -0.2603
                      0   -0.1684
                      2    -0.122
                      4  -0.07566
                      6  -0.02912
                      8   0.01742
                     10   0.06372
                     12   0.09553
                     14     0.104
                     16   0.08258
                     18   0.04337
                     20  0.008645
                     25  -0.01553
                     30  -0.01553
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.04427
                     -4   0.04427
                      0   0.05916
                      2   0.06646
                      4   0.07376
                      6   0.08088
                      8     0.088
                     10   0.09488
                     12   0.09961
                     14    0.1009
                     16   0.09768
                     18   0.09186
                     20   0.08666
                     25   0.08296
                     30   0.08296
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.09671
                     -4   0.09671
                      0   0.08664
                      2    0.0887
                      4   0.09075
                      6   0.09985
                      8     0.109
                     10    0.1249
                     12    0.1358
                     14    0.1387
                     16    0.1313
                     18    0.1179
                     20    0.1072
                     25    0.1025
                     30    0.1025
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
                     -8  0.004697
                     -4  0.004697
                      0   -0.0337
                      2  -0.05281
                      4  -0.07193
                      6  -0.09087
                      8   -0.1098
                     10   -0.1284
                     12   -0.1412
                     14   -0.1446
                     16    -0.136
                     18   -0.1202
                     20   -0.1062
                     25   -0.0964
                     30   -0.0964
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4996
                     -4   -0.4996
                      0    -0.511
                      2   -0.5155
                      4     -0.52
                      6   -0.5232
                      8   -0.5264
                     10   -0.5283
                     12   -0.5296
                     14     -0.53
                     16   -0.5291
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
                     -8  -0.06215
                     -4  -0.06215
                      0  -0.01087
                      2    0.0148
                      4   0.04046
                      6   0.06603
                      8    0.0916
                     10    0.1168
                     12    0.1342
                     14    0.1388
                     16    0.1271
                     18    0.1057
                     20   0.08678
                     25    0.0735
                     30    0.0735
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.4214
                     -4    0.4214
                      0     0.445
                      2    0.4583
                      4    0.4715
                      6     0.486
                      8    0.5005
                     10    0.5158
                     12    0.5263
                     14    0.5291
                     16     0.522
                     18     0.509
                     20    0.4977
                     25    0.4902
                     30    0.4902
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
                  -90    0.3508    0.3508    0.3508    0.3508    0.3508    0.3508
                  -60    0.3038    0.3038    0.3038    0.3038    0.3038    0.3038
                  -40    0.2255    0.2255    0.2255    0.2255    0.2255    0.2255
                  -30    0.1754    0.1754    0.1754    0.1754    0.1754    0.1754
                  -16      0.12     0.132    0.1283    0.1189    0.1106    0.1004
                  -14    0.1022    0.1125    0.1098    0.1022   0.09529   0.08653
                  -12   0.08635   0.09471   0.09242   0.08563   0.07903   0.06968
                  -10    0.0706   0.07579   0.07162   0.06305   0.05525   0.04609
                   -8   0.04899   0.05019   0.04616   0.04102   0.03777   0.03521
                   -6   0.03326   0.03684    0.0374   0.03641   0.03584   0.03414
                   -4   0.03133   0.03133   0.03133   0.03133   0.03133   0.03133
                   -2   0.02067   0.02067   0.02067   0.02067   0.02067   0.02067
                    0   0.01001   0.01001   0.01001   0.01001   0.01001   0.01001
                    2 -0.0006488 -0.0006488 -0.0006488 -0.0006488 -0.0006488 -0.0006488
                    4  -0.01131  -0.01131  -0.01131  -0.01131  -0.01131  -0.01131
                    6  -0.02197  -0.02197  -0.02197  -0.02197  -0.02197  -0.02197
                    8  -0.03263  -0.03263  -0.03263  -0.03263  -0.03263  -0.03263
                   10  -0.03749  -0.04048  -0.04073  -0.03991    -0.039  -0.03792
                   12   -0.0432  -0.04864  -0.04906   -0.0475  -0.04578  -0.04381
                   14  -0.04752  -0.05516  -0.05602  -0.05416  -0.05201  -0.04957
                   16  -0.05744  -0.06447  -0.06462  -0.06212  -0.05954  -0.05673
                   18  -0.07596  -0.08023  -0.07956  -0.07726  -0.07494  -0.07225
                   20   -0.1051   -0.1036    -0.101   -0.0989  -0.09693  -0.09515
                   22   -0.1276   -0.1284   -0.1274   -0.1244   -0.1227   -0.1217
                   24   -0.1421   -0.1425   -0.1423   -0.1418   -0.1411   -0.1403
                   30   -0.1754   -0.1754   -0.1754   -0.1754   -0.1754   -0.1754
                   40   -0.2255   -0.2255   -0.2255   -0.2255   -0.2255   -0.2255
                   60   -0.3038   -0.3038   -0.3038   -0.3038   -0.3038   -0.3038
                   90   -0.3508   -0.3508   -0.3508   -0.3508   -0.3508   -0.3508
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.642
                     -4    -1.642
                      0    -1.694
                      2    -1.717
                      4    -1.739
                      6    -1.757
                      8    -1.775
                     10    -1.789
                     12    -1.798
                     14    -1.801
                     16    -1.795
                     18    -1.783
                     20    -1.772
                     25    -1.762
                     30    -1.762
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.6487
                     -4   -0.6487
                      0   -0.6964
                      2   -0.7254
                      4   -0.7544
                      6   -0.7879
                      8   -0.8214
                     10   -0.8586
                     12   -0.8841
                     14   -0.8909
                     16   -0.8737
                     18   -0.8422
                     20    -0.815
                     25   -0.7976
                     30   -0.7976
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
                     -8   0.04417
                     -4   0.04005
                      0   0.02691
                      2   0.02241
                      4   0.01933
                      6   0.01763
                      8   0.01735
                     10   0.01846
                     12   0.02005
                     14   0.02058
                     16   0.01932
                     18    0.0178
                     20   0.01729
                     25    0.0174
                     30    0.0174
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1003
                     -4    0.1003
                      0    0.0301
                      2 -0.005055
                      4  -0.04022
                      6  -0.07528
                      8   -0.1103
                     10    -0.145
                     12   -0.1688
                     14   -0.1751
                     16   -0.1591
                     18   -0.1298
                     20   -0.1037
                     25  -0.08552
                     30  -0.08552
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01698
                     -4  -0.01698
                      0  -0.01711
                      2  -0.01684
                      4  -0.01658
                      6  -0.01615
                      8  -0.01573
                     10  -0.01309
                     12  -0.01128
                     14  -0.01081
                     16  -0.01202
                     18  -0.01425
                     20  -0.01581
                     25  -0.01603
                     30  -0.01603
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  0.002406
                     -4  0.002406
                      0 -0.001615
                      2 -0.0005851
                      4 0.0004447
                      6  0.004495
                      8  0.008545
                     10   0.01551
                     12   0.02029
                     14   0.02156
                     16   0.01834
                     18   0.01245
                     20  0.007781
                     25  0.005677
                     30  0.005677
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
