<?xml version="1.0"?>
<!--
  wing15_sm05 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 20% chord from 0.15 m, 0.799 kg (3S1P), margin 5%.
  Moment reference = CG at x 0.2072 m aft of the root leading edge (vortex-lattice neutral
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
                     -8     4.772
                     -4     4.772
                      0     4.816
                      2     4.831
                      4     4.847
                      6     4.857
                      8     4.866
                     10     4.869
                     12     4.871
                     14     4.872
                     16     4.871
                     18     4.868
                     20     4.865
                     25      4.86
                     30      4.86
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
                     -8   0.04351
                     -4   0.04351
                      0   0.05833
                      2    0.0656
                      4   0.07287
                      6   0.07996
                      8   0.08704
                     10    0.0939
                     12   0.09864
                     14   0.09992
                     16   0.09679
                     18   0.09099
                     20    0.0858
                     25   0.08207
                     30   0.08207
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
                     -8   -0.0619
                     -4   -0.0619
                      0  -0.01092
                      2   0.01459
                      4   0.04011
                      6   0.06553
                      8   0.09094
                     10     0.116
                     12    0.1334
                     14    0.1381
                     16    0.1266
                     18    0.1054
                     20   0.08647
                     25   0.07311
                     30   0.07311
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
                  -90    0.3277    0.3277    0.3277    0.3277    0.3277    0.3277
                  -60    0.2838    0.2838    0.2838    0.2838    0.2838    0.2838
                  -40    0.2106    0.2106    0.2106    0.2106    0.2106    0.2106
                  -30    0.1638    0.1638    0.1638    0.1638    0.1638    0.1638
                  -16    0.1019    0.1146    0.1121    0.1034   0.09517   0.08495
                  -14    0.0854   0.09621   0.09452   0.08754   0.08068   0.07179
                  -12   0.07077   0.07934   0.07783   0.07154   0.06475   0.05491
                  -10   0.05588   0.06073   0.05679   0.04818   0.04003   0.03033
                   -8   0.03424   0.03488   0.03144   0.02702   0.02371    0.0216
                   -6   0.02166   0.02501   0.02689   0.02688   0.02621   0.02427
                   -4   0.02412   0.02412   0.02412   0.02412   0.02412   0.02412
                   -2   0.01663   0.01663   0.01663   0.01663   0.01663   0.01663
                    0  0.009136  0.009136  0.009136  0.009136  0.009136  0.009136
                    2  0.001644  0.001644  0.001644  0.001644  0.001644  0.001644
                    4 -0.005847 -0.005847 -0.005847 -0.005847 -0.005847 -0.005847
                    6  -0.01334  -0.01334  -0.01334  -0.01334  -0.01334  -0.01334
                    8  -0.02083  -0.02083  -0.02083  -0.02083  -0.02083  -0.02083
                   10  -0.02228  -0.02562  -0.02605  -0.02533  -0.02446  -0.02341
                   12   -0.0249  -0.03089  -0.03158  -0.03011  -0.02842  -0.02647
                   14   -0.0267  -0.03536  -0.03669  -0.03494  -0.03275   -0.0302
                   16  -0.03702  -0.04519  -0.04584  -0.04341  -0.04066   -0.0375
                   18  -0.05979  -0.06472   -0.0642  -0.06176  -0.05922  -0.05617
                   20  -0.09408  -0.09138  -0.08915   -0.0867   -0.0845  -0.08244
                   22   -0.1179    -0.119   -0.1179   -0.1143   -0.1126   -0.1114
                   24   -0.1324   -0.1329   -0.1327   -0.1322   -0.1314   -0.1305
                   30   -0.1638   -0.1638   -0.1638   -0.1638   -0.1638   -0.1638
                   40   -0.2106   -0.2106   -0.2106   -0.2106   -0.2106   -0.2106
                   60   -0.2838   -0.2838   -0.2838   -0.2838   -0.2838   -0.2838
                   90   -0.3277   -0.3277   -0.3277   -0.3277   -0.3277   -0.3277
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.547
                     -4    -1.547
                      0    -1.597
                      2    -1.619
                      4     -1.64
                      6    -1.657
                      8    -1.674
                     10    -1.687
                     12    -1.696
                     14    -1.699
                     16    -1.693
                     18    -1.682
                     20    -1.671
                     25    -1.662
                     30    -1.662
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5369
                     -4   -0.5369
                      0    -0.574
                      2   -0.5971
                      4   -0.6202
                      6   -0.6474
                      8   -0.6747
                     10   -0.7054
                     12   -0.7266
                     14   -0.7323
                     16   -0.7183
                     18   -0.6923
                     20   -0.6699
                     25   -0.6556
                     30   -0.6556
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
                     -8   0.04378
                     -4   0.03959
                      0   0.02645
                      2   0.02195
                      4   0.01885
                      6   0.01714
                      8   0.01684
                     10   0.01793
                     12   0.01951
                     14   0.02005
                     16   0.01882
                     18    0.0173
                     20   0.01679
                     25    0.0169
                     30    0.0169
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.09932
                     -4   0.09932
                      0   0.02955
                      2 -0.005409
                      4  -0.04037
                      6  -0.07523
                      8   -0.1101
                     10   -0.1446
                     12   -0.1684
                     14   -0.1748
                     16   -0.1591
                     18   -0.1299
                     20   -0.1039
                     25  -0.08562
                     30  -0.08562
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01666
                     -4  -0.01666
                      0  -0.01676
                      2  -0.01651
                      4  -0.01626
                      6  -0.01585
                      8  -0.01544
                     10  -0.01292
                     12  -0.01118
                     14   -0.0107
                     16  -0.01185
                     18  -0.01399
                     20  -0.01551
                     25  -0.01573
                     30  -0.01573
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8 -0.001863
                     -4 -0.001863
                      0 -0.002249
                      2 -0.0008681
                      4 0.0005125
                      6   0.00344
                      8  0.006367
                     10   0.01077
                     12   0.01381
                     14   0.01463
                     16   0.01263
                     18  0.008902
                     20  0.005852
                     25  0.004313
                     30  0.004313
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
