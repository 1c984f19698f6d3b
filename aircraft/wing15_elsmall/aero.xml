<?xml version="1.0"?>
<!--
  wing15_elsmall aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 15% chord from 0.22 m, 0.799 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2023 m aft of the root leading edge (vortex-lattice neutral
  point 0.2183 m minus a 7% static margin of the 0.2281 m MAC).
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
              -16   -0.5991   -0.6224   -0.6355   -0.6419    -0.646   -0.6479
              -14   -0.5557   -0.5799   -0.5953   -0.6041   -0.6101   -0.6136
              -12   -0.5191    -0.544   -0.5615   -0.5727   -0.5811   -0.5886
              -10   -0.4897   -0.5169   -0.5393   -0.5584    -0.575   -0.5932
               -8   -0.4774   -0.5108   -0.5407   -0.5637   -0.5809   -0.5928
               -6   -0.4719    -0.493   -0.5044   -0.5057   -0.5051   -0.5028
               -4   -0.3735   -0.3735   -0.3735   -0.3735   -0.3735   -0.3735
               -2   -0.2144   -0.2144   -0.2144   -0.2144   -0.2144   -0.2144
                0  -0.05527  -0.05527  -0.05527  -0.05527  -0.05527  -0.05527
                2    0.1039    0.1039    0.1039    0.1039    0.1039    0.1039
                4     0.263     0.263     0.263     0.263     0.263     0.263
                6    0.4221    0.4221    0.4221    0.4221    0.4221    0.4221
                8    0.5812    0.5812    0.5812    0.5812    0.5812    0.5812
               10    0.7379    0.7393    0.7398      0.74    0.7402    0.7403
               12    0.8372    0.8455    0.8496    0.8519    0.8537     0.856
               14    0.8555    0.8714    0.8794    0.8841    0.8876    0.8921
               16    0.7731    0.7954    0.8072    0.8142    0.8195    0.8265
               18    0.6413    0.6618    0.6729    0.6796    0.6848    0.6916
               20    0.5321    0.5458    0.5534     0.558    0.5616    0.5664
               22    0.4643    0.4699     0.473     0.475    0.4765    0.4785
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
                 -8     1.041
                 -4     1.041
                  0     1.076
                  2     1.093
                  4      1.11
                  6     1.127
                  8     1.144
                 10      1.16
                 12     1.171
                 14     1.174
                 16     1.167
                 18     1.153
                 20     1.141
                 25     1.132
                 30     1.132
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
                     -8     4.936
                     -4     4.936
                      0     4.981
                      2     4.998
                      4     5.015
                      6     5.025
                      8     5.036
                     10     5.041
                     12     5.044
                     14     5.045
                     16     5.043
                     18     5.039
                     20     5.034
                     25     5.029
                     30     5.029
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <!-- Profile and induced drag (AeroBuildup) + 0.0170 off-wing parasitic + 0.0055 surface finish; elevon deflection drag
           0.1066 per rad^2 (NeuralFoil section, elevon-span share). -->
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
                  -16    0.2294    0.2282    0.2224    0.2156    0.2095    0.2027
                  -14    0.2049    0.2029    0.1969    0.1898    0.1834    0.1763
                  -12    0.1791    0.1761    0.1696    0.1622    0.1558    0.1487
                  -10    0.1523     0.148    0.1405    0.1321    0.1248    0.1164
                   -8    0.1225     0.116    0.1069     0.098   0.09086   0.08355
                   -6   0.08519   0.08001   0.07325   0.06709   0.06232   0.05762
                   -4   0.05661   0.05308   0.04967   0.04707   0.04525   0.04346
                   -2   0.04318   0.04107   0.03933   0.03791   0.03696   0.03603
                    0   0.03758   0.03583   0.03455   0.03364   0.03301   0.03227
                    2   0.03811   0.03628   0.03498   0.03401   0.03324   0.03235
                    4   0.04127   0.03903   0.03762   0.03667   0.03598   0.03521
                    6   0.04617   0.04369   0.04219   0.04117   0.04043   0.03965
                    8   0.05277   0.05065    0.0492   0.04807   0.04719   0.04625
                   10   0.06228   0.06051   0.05897   0.05759   0.05646   0.05524
                   12   0.07467   0.07316   0.07145   0.06973   0.06827   0.06667
                   14    0.0893    0.0879   0.08593   0.08386   0.08211   0.08017
                   16    0.1108    0.1083    0.1051    0.1023    0.1001   0.09781
                   18    0.1363    0.1337    0.1305    0.1274     0.125    0.1225
                   20     0.171    0.1661    0.1608    0.1581    0.1561    0.1542
                   22    0.2016     0.201     0.198     0.195    0.1929    0.1914
                   24    0.2293    0.2294    0.2293    0.2287    0.2277    0.2269
                   30      0.33      0.33      0.33      0.33      0.33      0.33
                   40    0.5258    0.5258    0.5258    0.5258    0.5258    0.5258
                   60      0.93      0.93      0.93      0.93      0.93      0.93
                   90      1.23      1.23      1.23      1.23      1.23      1.23
              </tableData>
            </table>
            <product> <value> 0.1066 </value> <property> aero/de-rad </property> <property> aero/de-rad </property> </product>
            <product> <value> 0.1066 </value> <property> aero/da-rad </property> <property> aero/da-rad </property> </product>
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
                     -8   -0.1714
                     -4   -0.1714
                      0   -0.1746
                      2   -0.1717
                      4   -0.1688
                      6   -0.1613
                      8   -0.1538
                     10   -0.1418
                     12   -0.1335
                     14   -0.1312
                     16   -0.1367
                     18   -0.1469
                     20   -0.1551
                     25   -0.1591
                     30   -0.1591
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2584
                     -4   -0.2584
                      0   -0.1675
                      2   -0.1216
                      4  -0.07579
                      6  -0.02975
                      8   0.01629
                     10   0.06213
                     12   0.09386
                     14    0.1025
                     16    0.0816
                     18   0.04279
                     20  0.008228
                     25  -0.01604
                     30  -0.01604
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.04509
                     -4   0.04509
                      0   0.05978
                      2   0.06697
                      4   0.07417
                      6   0.08118
                      8    0.0882
                     10   0.09498
                     12   0.09967
                     14    0.1009
                     16   0.09785
                     18   0.09212
                     20   0.08697
                     25   0.08327
                     30   0.08327
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.06343
                     -4   0.06343
                      0   0.05642
                      2   0.05829
                      4   0.06017
                      6   0.06739
                      8   0.07461
                     10     0.087
                     12   0.09557
                     14    0.0979
                     16   0.09226
                     18   0.08177
                     20   0.07335
                     25   0.06954
                     30   0.06954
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
                     -8   0.00292
                     -4   0.00292
                      0  -0.03534
                      2  -0.05439
                      4  -0.07343
                      6   -0.0923
                      8   -0.1112
                     10   -0.1297
                     12   -0.1425
                     14    -0.146
                     16   -0.1376
                     18   -0.1219
                     20   -0.1079
                     25  -0.09791
                     30  -0.09791
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4986
                     -4   -0.4986
                      0   -0.5098
                      2   -0.5142
                      4   -0.5186
                      6   -0.5217
                      8   -0.5248
                     10   -0.5266
                     12   -0.5279
                     14   -0.5282
                     16   -0.5274
                     18   -0.5258
                     20   -0.5242
                     25   -0.5226
                     30   -0.5226
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06151
                     -4  -0.06151
                      0  -0.01039
                      2   0.01519
                      4   0.04077
                      6   0.06626
                      8   0.09174
                     10    0.1169
                     12    0.1343
                     14    0.1391
                     16    0.1276
                     18    0.1063
                     20   0.08728
                     25   0.07384
                     30   0.07384
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.2527
                     -4    0.2527
                      0    0.2666
                      2    0.2749
                      4    0.2831
                      6    0.2925
                      8    0.3019
                     10    0.3123
                     12    0.3194
                     14    0.3214
                     16    0.3167
                     18    0.3079
                     20    0.3003
                     25    0.2953
                     30    0.2953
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
                  -90    0.3535    0.3535    0.3535    0.3535    0.3535    0.3535
                  -60    0.3062    0.3062    0.3062    0.3062    0.3062    0.3062
                  -40    0.2272    0.2272    0.2272    0.2272    0.2272    0.2272
                  -30    0.1768    0.1768    0.1768    0.1768    0.1768    0.1768
                  -16    0.1076    0.1225    0.1215     0.114     0.106   0.09579
                  -14   0.09083    0.1034    0.1031   0.09725   0.09069   0.08184
                  -12   0.07597    0.0858   0.08557   0.08038   0.07384   0.06385
                  -10   0.06086   0.06634   0.06329   0.05543   0.04758   0.03794
                   -8   0.03857   0.03959   0.03755   0.03496   0.03272   0.03112
                   -6    0.0284   0.03228   0.03614   0.03739    0.0369   0.03478
                   -4   0.03195   0.03195   0.03195   0.03195   0.03195   0.03195
                   -2   0.02126   0.02126   0.02126   0.02126   0.02126   0.02126
                    0   0.01056   0.01056   0.01056   0.01056   0.01056   0.01056
                    2 -0.0001385 -0.0001385 -0.0001385 -0.0001385 -0.0001385 -0.0001385
                    4  -0.01084  -0.01084  -0.01084  -0.01084  -0.01084  -0.01084
                    6  -0.02153  -0.02153  -0.02153  -0.02153  -0.02153  -0.02153
                    8  -0.03223  -0.03223  -0.03223  -0.03223  -0.03223  -0.03223
                   10  -0.03568  -0.03964  -0.04024  -0.03951  -0.03857  -0.03743
                   12  -0.04031  -0.04744  -0.04841  -0.04693   -0.0451  -0.04295
                   14  -0.04368  -0.05419  -0.05616  -0.05454  -0.05223  -0.04947
                   16  -0.05377  -0.06419  -0.06558  -0.06334  -0.06055   -0.0573
                   18  -0.07459  -0.08171  -0.08193  -0.07955  -0.07687   -0.0737
                   20   -0.1057   -0.1038   -0.1032    -0.101  -0.09895  -0.09686
                   22   -0.1279   -0.1295   -0.1288   -0.1252   -0.1239    -0.123
                   24   -0.1429   -0.1436   -0.1434    -0.143   -0.1422   -0.1413
                   30   -0.1768   -0.1768   -0.1768   -0.1768   -0.1768   -0.1768
                   40   -0.2272   -0.2272   -0.2272   -0.2272   -0.2272   -0.2272
                   60   -0.3062   -0.3062   -0.3062   -0.3062   -0.3062   -0.3062
                   90   -0.3535   -0.3535   -0.3535   -0.3535   -0.3535   -0.3535
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.669
                     -4    -1.669
                      0    -1.721
                      2    -1.743
                      4    -1.765
                      6    -1.782
                      8      -1.8
                     10    -1.813
                     12    -1.822
                     14    -1.824
                     16    -1.818
                     18    -1.807
                     20    -1.797
                     25    -1.787
                     30    -1.787
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4478
                     -4   -0.4478
                      0   -0.4755
                      2   -0.4932
                      4   -0.5108
                      6    -0.532
                      8   -0.5532
                     10   -0.5774
                     12   -0.5941
                     14   -0.5987
                     16   -0.5876
                     18   -0.5672
                     20   -0.5495
                     25   -0.5383
                     30   -0.5383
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
                     -8   0.04453
                     -4   0.04027
                      0    0.0271
                      2   0.02257
                      4   0.01945
                      6   0.01771
                      8   0.01738
                     10   0.01843
                     12   0.01999
                     14   0.02053
                     16   0.01931
                     18   0.01782
                     20   0.01733
                     25   0.01746
                     30   0.01746
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.09971
                     -4   0.09971
                      0   0.02995
                      2  -0.00501
                      4  -0.03997
                      6  -0.07482
                      8   -0.1097
                     10   -0.1441
                     12    -0.168
                     14   -0.1745
                     16   -0.1588
                     18   -0.1296
                     20   -0.1036
                     25   -0.0852
                     30   -0.0852
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01733
                     -4  -0.01733
                      0  -0.01748
                      2  -0.01726
                      4  -0.01705
                      6  -0.01669
                      8  -0.01633
                     10  -0.01401
                     12   -0.0124
                     14  -0.01196
                     16  -0.01302
                     18  -0.01499
                     20  -0.01639
                     25  -0.01658
                     30  -0.01658
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8 -0.005135
                     -4 -0.005135
                      0 -0.002931
                      2 -0.001526
                      4 -0.0001219
                      6  0.001557
                      8  0.003237
                     10  0.005152
                     12  0.006477
                     14  0.006837
                     16  0.005965
                     18  0.004344
                     20  0.002943
                     25  0.002057
                     30  0.002057
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
