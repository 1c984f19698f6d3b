<?xml version="1.0"?>
<!--
  wing15_wl20 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.2 m / 0.025 m^2, elevons 20% chord from 0.15 m, 0.799 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2038 m aft of the root leading edge (vortex-lattice neutral
  point 0.2197 m minus a 7% static margin of the 0.2281 m MAC).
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
              -16   -0.6026   -0.6247   -0.6366   -0.6429   -0.6478   -0.6504
              -14   -0.5589   -0.5814   -0.5955   -0.6044   -0.6113   -0.6156
              -12   -0.5218   -0.5448    -0.561   -0.5722   -0.5812   -0.5886
              -10   -0.4918   -0.5164    -0.537   -0.5554   -0.5725   -0.5921
               -8   -0.4784   -0.5094   -0.5386   -0.5633   -0.5825   -0.5968
               -6   -0.4784   -0.4981   -0.5081   -0.5109   -0.5093   -0.5067
               -4   -0.3764   -0.3764   -0.3764   -0.3764   -0.3764   -0.3764
               -2   -0.2162   -0.2162   -0.2162   -0.2162   -0.2162   -0.2162
                0  -0.05602  -0.05602  -0.05602  -0.05602  -0.05602  -0.05602
                2    0.1042    0.1042    0.1042    0.1042    0.1042    0.1042
                4    0.2644    0.2644    0.2644    0.2644    0.2644    0.2644
                6    0.4245    0.4245    0.4245    0.4245    0.4245    0.4245
                8    0.5847    0.5847    0.5847    0.5847    0.5847    0.5847
               10    0.7417    0.7433     0.744    0.7443    0.7445    0.7447
               12     0.839    0.8475    0.8517    0.8542     0.856    0.8584
               14    0.8543    0.8705    0.8788    0.8836    0.8871    0.8918
               16    0.7688    0.7911    0.8029      0.81    0.8153    0.8223
               18    0.6365    0.6567    0.6677    0.6744    0.6795    0.6862
               20    0.5286     0.542    0.5494    0.5539    0.5575    0.5621
               22    0.4629    0.4682    0.4713    0.4732    0.4746    0.4766
               24     0.457    0.4586    0.4595    0.4601    0.4605    0.4611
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
                 -8     1.572
                 -4     1.572
                  0     1.624
                  2     1.643
                  4     1.662
                  6     1.673
                  8     1.685
                 10     1.689
                 12     1.691
                 14     1.692
                 16      1.69
                 18     1.687
                 20     1.682
                 25     1.676
                 30     1.676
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
                     -8      4.94
                     -4      4.94
                      0     4.996
                      2     5.019
                      4     5.043
                      6      5.06
                      8     5.078
                     10     5.091
                     12     5.099
                     14     5.101
                     16     5.095
                     18     5.085
                     20     5.074
                     25     5.065
                     30     5.065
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
                  -16    0.2292    0.2286    0.2231    0.2161    0.2099     0.203
                  -14    0.2049    0.2036    0.1977    0.1904     0.184    0.1767
                  -12    0.1793    0.1769    0.1705    0.1629    0.1564    0.1493
                  -10    0.1524    0.1488    0.1415    0.1331    0.1257     0.117
                   -8     0.123     0.117    0.1077   0.09821   0.09078   0.08335
                   -6   0.08504   0.08038   0.07372    0.0673   0.06203   0.05697
                   -4   0.05654   0.05322   0.04995   0.04724   0.04542   0.04359
                   -2   0.04371   0.04172   0.03994    0.0384   0.03741   0.03645
                    0   0.03852   0.03666   0.03531   0.03436   0.03365   0.03287
                    2   0.03901   0.03705   0.03567   0.03464   0.03384   0.03289
                    4   0.04194   0.03956   0.03805   0.03703   0.03628   0.03545
                    6   0.04637   0.04375   0.04217   0.04108   0.04029   0.03944
                    8    0.0523   0.05006   0.04854   0.04735   0.04643   0.04544
                   10   0.06098    0.0591   0.05751   0.05608   0.05492   0.05366
                   12   0.07242   0.07079   0.06903   0.06726   0.06578   0.06416
                   14   0.08615   0.08466   0.08261   0.08043   0.07862   0.07664
                   16    0.1075    0.1051    0.1019   0.09884   0.09652   0.09413
                   18    0.1342    0.1313     0.128    0.1249    0.1224    0.1198
                   20    0.1706    0.1665    0.1606    0.1569    0.1548    0.1528
                   22    0.2015     0.201    0.1981    0.1952     0.193    0.1911
                   24    0.2293    0.2294    0.2292    0.2287    0.2277    0.2269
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
                     -8   -0.3935
                     -4   -0.3935
                      0   -0.3906
                      2   -0.3843
                      4   -0.3779
                      6   -0.3666
                      8   -0.3553
                     10    -0.339
                     12    -0.328
                     14   -0.3252
                     16    -0.333
                     18   -0.3468
                     20   -0.3578
                     25   -0.3635
                     30   -0.3635
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.3863
                     -4   -0.3863
                      0   -0.2855
                      2   -0.2345
                      4   -0.1834
                      6   -0.1319
                      8  -0.08034
                     10  -0.02893
                     12  0.005863
                     14   0.01459
                     16 -0.009894
                     18  -0.05355
                     20  -0.09171
                     25   -0.1177
                     30   -0.1177
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1296
                     -4    0.1296
                      0    0.1513
                      2    0.1618
                      4    0.1723
                      6    0.1823
                      8    0.1924
                     10    0.2019
                     12    0.2084
                     14      0.21
                     16    0.2054
                     18    0.1973
                     20    0.1902
                     25    0.1851
                     30    0.1851
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1283
                     -4    0.1283
                      0    0.1228
                      2    0.1228
                      4    0.1228
                      6    0.1257
                      8    0.1285
                     10     0.134
                     12    0.1378
                     14    0.1387
                     16    0.1361
                     18    0.1314
                     20    0.1279
                     25    0.1265
                     30    0.1265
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
                     -8  -0.02104
                     -4  -0.02104
                      0   -0.0651
                      2  -0.08697
                      4   -0.1088
                      6   -0.1304
                      8   -0.1521
                     10   -0.1732
                     12   -0.1874
                     14    -0.191
                     16    -0.181
                     18   -0.1631
                     20   -0.1473
                     25   -0.1364
                     30   -0.1364
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5148
                     -4   -0.5148
                      0   -0.5286
                      2   -0.5342
                      4   -0.5398
                      6   -0.5441
                      8   -0.5484
                     10   -0.5514
                     12   -0.5534
                     14   -0.5538
                     16   -0.5525
                     18     -0.55
                     20   -0.5475
                     25   -0.5453
                     30   -0.5453
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.0523
                     -4   -0.0523
                      0  0.002401
                      2   0.02975
                      4   0.05709
                      6    0.0843
                      8    0.1115
                     10    0.1383
                     12    0.1564
                     14    0.1609
                     16    0.1482
                     18    0.1255
                     20    0.1055
                     25   0.09178
                     30   0.09178
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.3481
                     -4    0.3481
                      0     0.368
                      2    0.3767
                      4    0.3853
                      6    0.3924
                      8    0.3995
                     10     0.405
                     12    0.4086
                     14    0.4096
                     16     0.407
                     18    0.4024
                     20     0.398
                     25    0.3944
                     30    0.3944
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
                  -90    0.3458    0.3458    0.3458    0.3458    0.3458    0.3458
                  -60    0.2994    0.2994    0.2994    0.2994    0.2994    0.2994
                  -40    0.2223    0.2223    0.2223    0.2223    0.2223    0.2223
                  -30    0.1729    0.1729    0.1729    0.1729    0.1729    0.1729
                  -16    0.1049    0.1183    0.1161    0.1074   0.09924   0.08902
                  -14   0.08877    0.1003   0.09893   0.09209   0.08537   0.07658
                  -12   0.07474     0.084   0.08294   0.07693   0.07049   0.06099
                  -10   0.06081   0.06649   0.06318   0.05511   0.04734   0.03817
                   -8   0.04062   0.04203   0.03936   0.03543   0.03263   0.03052
                   -6   0.02935   0.03318   0.03533   0.03541    0.0347   0.03269
                   -4   0.03061   0.03061   0.03061   0.03061   0.03061   0.03061
                   -2   0.02028   0.02028   0.02028   0.02028   0.02028   0.02028
                    0  0.009938  0.009938  0.009938  0.009938  0.009938  0.009938
                    2   -0.0004   -0.0004   -0.0004   -0.0004   -0.0004   -0.0004
                    4  -0.01074  -0.01074  -0.01074  -0.01074  -0.01074  -0.01074
                    6  -0.02108  -0.02108  -0.02108  -0.02108  -0.02108  -0.02108
                    8  -0.03141  -0.03141  -0.03141  -0.03141  -0.03141  -0.03141
                   10  -0.03517  -0.03855  -0.03894  -0.03813  -0.03717  -0.03604
                   12   -0.0398  -0.04594  -0.04661  -0.04504  -0.04322  -0.04114
                   14  -0.04288  -0.05174   -0.0531  -0.05133  -0.04907  -0.04645
                   16  -0.05257  -0.06089  -0.06151  -0.05908  -0.05636  -0.05333
                   18  -0.07163  -0.07711   -0.0768  -0.07448  -0.07203  -0.06915
                   20   -0.1023   -0.1002  -0.09812  -0.09626   -0.0943  -0.09245
                   22   -0.1246   -0.1257    -0.125   -0.1218   -0.1202   -0.1193
                   24   -0.1397   -0.1402     -0.14   -0.1395   -0.1389    -0.138
                   30   -0.1729   -0.1729   -0.1729   -0.1729   -0.1729   -0.1729
                   40   -0.2223   -0.2223   -0.2223   -0.2223   -0.2223   -0.2223
                   60   -0.2994   -0.2994   -0.2994   -0.2994   -0.2994   -0.2994
                   90   -0.3458   -0.3458   -0.3458   -0.3458   -0.3458   -0.3458
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.632
                     -4    -1.632
                      0      -1.7
                      2     -1.73
                      4     -1.76
                      6    -1.786
                      8    -1.811
                     10    -1.833
                     12    -1.847
                     14     -1.85
                     16     -1.84
                     18    -1.822
                     20    -1.806
                     25    -1.793
                     30    -1.793
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5602
                     -4   -0.5602
                      0   -0.6002
                      2   -0.6183
                      4   -0.6365
                      6   -0.6525
                      8   -0.6684
                     10   -0.6819
                     12   -0.6909
                     14   -0.6932
                     16   -0.6868
                     18   -0.6754
                     20   -0.6649
                     25   -0.6569
                     30   -0.6569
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
                     -8   0.09243
                     -4   0.08829
                      0   0.06729
                      2   0.05878
                      4    0.0517
                      6   0.04593
                      8    0.0416
                     10   0.03863
                     12   0.03742
                     14   0.03722
                     16   0.03789
                     18   0.03987
                     20   0.04243
                     25    0.0446
                     30    0.0446
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8     0.127
                     -4     0.127
                      0   0.05168
                      2    0.0139
                      4  -0.02389
                      6  -0.06161
                      8  -0.09934
                     10   -0.1366
                     12   -0.1618
                     14   -0.1681
                     16   -0.1504
                     18   -0.1187
                     20  -0.09101
                     25  -0.07198
                     30  -0.07198
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.03245
                     -4  -0.03245
                      0  -0.03257
                      2  -0.03232
                      4  -0.03207
                      6  -0.03165
                      8  -0.03124
                     10  -0.02871
                     12    -0.027
                     14  -0.02657
                     16  -0.02778
                     18  -0.02992
                     20  -0.03133
                     25  -0.03154
                     30  -0.03154
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01167
                     -4  -0.01167
                      0  -0.01141
                      2  -0.01021
                      4  -0.00902
                      6 -0.006787
                      8 -0.004554
                     10 -0.001344
                     12 0.0008274
                     14  0.001372
                     16 -0.0001562
                     18 -0.002881
                     20 -0.005046
                     25 -0.006173
                     30 -0.006173
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
