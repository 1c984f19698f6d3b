<?xml version="1.0"?>
<!--
  wing15_light aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.363 m^2, winglets 0.12 m / 0.015 m^2, elevons 20% chord from 0.15 m, 0.7 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2066 m aft of the root leading edge (vortex-lattice neutral
  point 0.2242 m minus a 7% static margin of the 0.2510 m MAC).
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
              -16   -0.5992   -0.6195   -0.6289   -0.6355   -0.6393   -0.6391
              -14   -0.5574   -0.5792   -0.5914   -0.6005   -0.6057   -0.6065
              -12   -0.5222   -0.5454   -0.5602    -0.572   -0.5801   -0.5867
              -10   -0.4946   -0.5214   -0.5438   -0.5654   -0.5833   -0.6004
               -8    -0.486   -0.5209   -0.5503   -0.5726   -0.5845   -0.5932
               -6   -0.4797   -0.4951    -0.499   -0.4964   -0.4947   -0.4915
               -4   -0.3664   -0.3664   -0.3664   -0.3664   -0.3664   -0.3664
               -2   -0.2107   -0.2107   -0.2107   -0.2107   -0.2107   -0.2107
                0  -0.05495  -0.05495  -0.05495  -0.05495  -0.05495  -0.05495
                2    0.1008    0.1008    0.1008    0.1008    0.1008    0.1008
                4    0.2565    0.2565    0.2565    0.2565    0.2565    0.2565
                6    0.4122    0.4122    0.4122    0.4122    0.4122    0.4122
                8    0.5679    0.5679    0.5679    0.5679    0.5679    0.5679
               10    0.7234    0.7236    0.7236    0.7236    0.7236    0.7236
               12    0.8338    0.8399     0.843    0.8447    0.8463    0.8486
               14    0.8662    0.8783    0.8845    0.8881    0.8914    0.8963
               16    0.7998    0.8186    0.8287    0.8346    0.8401    0.8482
               18    0.6703    0.6886    0.6988    0.7047    0.7104    0.7188
               20    0.5531     0.566    0.5733    0.5776    0.5818     0.588
               22    0.4733    0.4788    0.4819    0.4838    0.4856    0.4884
               24    0.4602    0.4619    0.4629    0.4635     0.464    0.4649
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
                 -8    -30.77
                 -4    -30.77
                  0     -14.7
                  2    -9.637
                  4    -4.579
                  6     -2.04
                  8    0.4989
                 10     1.097
                 12     1.555
                 14     1.695
                 16       1.5
                 18     1.001
                 20    0.5197
                 25    -1.029
                 30    -1.029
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
                     -8     4.891
                     -4     4.891
                      0     4.939
                      2     4.957
                      4     4.975
                      6     4.987
                      8     4.998
                     10     5.003
                     12     5.006
                     14     5.007
                     16     5.006
                     18     5.002
                     20     4.998
                     25     4.991
                     30     4.991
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
                  -16    0.2278    0.2245    0.2169    0.2094    0.2035    0.1971
                  -14    0.2031    0.1991    0.1912    0.1834    0.1772    0.1707
                  -12     0.177    0.1721    0.1638     0.156    0.1499    0.1433
                  -10    0.1497    0.1437    0.1344    0.1255    0.1182    0.1104
                   -8    0.1194     0.111    0.1003   0.09149    0.0853    0.0792
                   -6   0.08262   0.07644     0.069   0.06251   0.05814    0.0547
                   -4   0.05499   0.05128   0.04798   0.04568   0.04411    0.0427
                   -2   0.04224   0.04029   0.03842   0.03713   0.03634   0.03553
                    0   0.03686   0.03515   0.03398   0.03315   0.03256   0.03187
                    2   0.03735   0.03559   0.03436   0.03344   0.03271   0.03185
                    4   0.04045    0.0384   0.03714   0.03629   0.03565   0.03494
                    6   0.04537   0.04317   0.04183    0.0409   0.04025   0.03956
                    8   0.05232    0.0504   0.04898    0.0479    0.0471   0.04627
                   10   0.06226   0.06052   0.05888   0.05751   0.05648    0.0554
                   12   0.07517   0.07353   0.07155   0.06976   0.06838   0.06693
                   14   0.09004   0.08849   0.08621   0.08406   0.08239   0.08065
                   16    0.1106    0.1079    0.1045    0.1017   0.09976   0.09776
                   18    0.1357    0.1327    0.1289    0.1259    0.1237    0.1216
                   20    0.1675    0.1622    0.1584     0.156    0.1543    0.1525
                   22    0.2011    0.1985    0.1951    0.1925     0.191      0.19
                   24    0.2294    0.2294    0.2287    0.2275    0.2268     0.226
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
                     -8   -0.1543
                     -4   -0.1543
                      0   -0.1585
                      2   -0.1559
                      4   -0.1533
                      6   -0.1458
                      8   -0.1384
                     10   -0.1261
                     12   -0.1167
                     14   -0.1139
                     16   -0.1179
                     18   -0.1281
                     20   -0.1379
                     25   -0.1429
                     30   -0.1429
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2385
                     -4   -0.2385
                      0   -0.1535
                      2   -0.1106
                      4   -0.0677
                      6  -0.02465
                      8   0.01841
                     10   0.06141
                     12   0.09438
                     14    0.1044
                     16   0.09044
                     18   0.05455
                     20    0.0199
                     25 -0.007506
                     30 -0.007506
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.0396
                     -4    0.0396
                      0   0.05359
                      2   0.06045
                      4   0.06731
                      6   0.07401
                      8    0.0807
                     10    0.0872
                     12   0.09219
                     14   0.09371
                     16   0.09159
                     18   0.08617
                     20   0.08093
                     25   0.07667
                     30   0.07667
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -26.62
                     -4    -26.62
                      0    -14.57
                      2    -10.29
                      4    -6.001
                      6    -3.538
                      8    -1.074
                     10   -0.4801
                     12   -0.0247
                     14     0.114
                     16  -0.07917
                     18   -0.5749
                     20    -1.054
                     25    -2.557
                     30    -2.557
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
                     -8  0.002036
                     -4  0.002036
                      0  -0.03408
                      2  -0.05205
                      4  -0.07002
                      6  -0.08782
                      8   -0.1056
                     10   -0.1232
                     12   -0.1366
                     14   -0.1407
                     16    -0.135
                     18   -0.1204
                     20   -0.1062
                     25  -0.09491
                     30  -0.09491
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4781
                     -4   -0.4781
                      0   -0.4898
                      2   -0.4944
                      4   -0.4991
                      6   -0.5025
                      8    -0.506
                     10   -0.5082
                     12   -0.5099
                     14   -0.5104
                     16   -0.5097
                     18   -0.5078
                     20   -0.5061
                     25   -0.5039
                     30   -0.5039
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.05909
                     -4  -0.05909
                      0 -0.009844
                      2    0.0148
                      4   0.03945
                      6     0.064
                      8   0.08855
                     10    0.1129
                     12    0.1315
                     14    0.1372
                     16    0.1293
                     18     0.109
                     20   0.08939
                     25   0.07377
                     30   0.07377
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -14.28
                     -4    -14.28
                      0     -7.71
                      2    -5.364
                      4    -3.019
                      6    -1.659
                      8   -0.3001
                     10   0.04688
                     12    0.3128
                     14    0.3938
                     16     0.281
                     18 -0.008476
                     20    -0.288
                     25    -1.118
                     30    -1.118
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
                  -90    0.3554    0.3554    0.3554    0.3554    0.3554    0.3554
                  -60    0.3078    0.3078    0.3078    0.3078    0.3078    0.3078
                  -40    0.2284    0.2284    0.2284    0.2284    0.2284    0.2284
                  -30    0.1777    0.1777    0.1777    0.1777    0.1777    0.1777
                  -16    0.1095    0.1157    0.1081   0.09867   0.09061   0.08083
                  -14   0.09283    0.0985   0.09253    0.0848   0.07786   0.06893
                  -12   0.07784   0.08248   0.07714   0.06959   0.06207    0.0516
                  -10   0.06203    0.0634   0.05564   0.04675   0.03965   0.03157
                   -8   0.04005   0.03987   0.03577   0.03259   0.03125   0.02964
                   -6   0.02991   0.03351    0.0338    0.0331   0.03187   0.02954
                   -4   0.02871   0.02871   0.02871   0.02871   0.02871   0.02871
                   -2   0.01838   0.01838   0.01838   0.01838   0.01838   0.01838
                    0  0.008055  0.008055  0.008055  0.008055  0.008055  0.008055
                    2 -0.002274 -0.002274 -0.002274 -0.002274 -0.002274 -0.002274
                    4   -0.0126   -0.0126   -0.0126   -0.0126   -0.0126   -0.0126
                    6  -0.02293  -0.02293  -0.02293  -0.02293  -0.02293  -0.02293
                    8  -0.03326  -0.03326  -0.03326  -0.03326  -0.03326  -0.03326
                   10  -0.03877  -0.04078  -0.04033  -0.03929  -0.03837  -0.03737
                   12  -0.04499  -0.04857   -0.0476  -0.04558  -0.04383  -0.04198
                   14   -0.0497  -0.05517  -0.05429  -0.05183  -0.04968  -0.04737
                   16  -0.05786  -0.06284  -0.06119  -0.05817  -0.05562  -0.05296
                   18  -0.07499  -0.07788  -0.07586   -0.0729  -0.07036   -0.0677
                   20  -0.09918  -0.09891  -0.09724  -0.09487  -0.09314  -0.09111
                   22   -0.1273   -0.1276   -0.1239   -0.1221   -0.1212   -0.1202
                   24   -0.1434   -0.1436    -0.143   -0.1421   -0.1413   -0.1408
                   30   -0.1777   -0.1777   -0.1777   -0.1777   -0.1777   -0.1777
                   40   -0.2284   -0.2284   -0.2284   -0.2284   -0.2284   -0.2284
                   60   -0.3078   -0.3078   -0.3078   -0.3078   -0.3078   -0.3078
                   90   -0.3554   -0.3554   -0.3554   -0.3554   -0.3554   -0.3554
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.483
                     -4    -1.483
                      0    -1.535
                      2    -1.558
                      4     -1.58
                      6    -1.599
                      8    -1.617
                     10    -1.632
                     12    -1.643
                     14    -1.646
                     16    -1.641
                     18    -1.629
                     20    -1.618
                     25    -1.606
                     30    -1.606
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8     27.07
                     -4     27.07
                      0     14.68
                      2     10.24
                      4     5.813
                      6     3.235
                      8    0.6566
                     10  -0.01847
                     12   -0.5359
                     14   -0.6935
                     16    -0.474
                     18   0.08924
                     20    0.6331
                     25     2.208
                     30     2.208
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
                     -8   0.04175
                     -4   0.03693
                      0    0.0245
                      2   0.02031
                      4   0.01749
                      6   0.01603
                      8   0.01595
                     10   0.01724
                     12   0.01916
                     14   0.02017
                     16   0.01889
                     18   0.01694
                     20   0.01597
                     25   0.01583
                     30   0.01583
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.09302
                     -4   0.09302
                      0   0.02673
                      2 -0.006483
                      4  -0.03969
                      6  -0.07281
                      8   -0.1059
                     10   -0.1388
                     12    -0.164
                     14   -0.1716
                     16    -0.161
                     18   -0.1335
                     20   -0.1071
                     25    -0.086
                     30    -0.086
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01646
                     -4  -0.01646
                      0  -0.01651
                      2  -0.01625
                      4  -0.01599
                      6  -0.01559
                      8   -0.0152
                     10  -0.01305
                     12   -0.0114
                     14   -0.0109
                     16   -0.0116
                     18  -0.01339
                     20  -0.01513
                     25  -0.01544
                     30  -0.01544
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8     25.12
                     -4     25.12
                      0     13.74
                      2      9.71
                      4     5.679
                      6     3.385
                      8     1.092
                     10    0.5803
                     12    0.1885
                     14   0.06905
                     16    0.2353
                     18    0.6619
                     20     1.074
                     25     2.472
                     30     2.472
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
