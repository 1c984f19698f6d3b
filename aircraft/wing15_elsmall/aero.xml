<?xml version="1.0"?>
<!--
  wing15_elsmall aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.12 m / 0.015 m^2, elevons 15% chord from 0.22 m, 0.799 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2024 m aft of the root leading edge (vortex-lattice neutral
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
              -16   -0.5985   -0.6218    -0.635   -0.6414   -0.6454   -0.6474
              -14   -0.5553   -0.5794   -0.5948   -0.6037   -0.6097   -0.6132
              -12   -0.5187   -0.5437   -0.5612   -0.5724   -0.5808   -0.5884
              -10   -0.4894   -0.5167   -0.5391   -0.5583    -0.575   -0.5933
               -8   -0.4773   -0.5108   -0.5406   -0.5636   -0.5806   -0.5924
               -6   -0.4716   -0.4927   -0.5039   -0.5051   -0.5044   -0.5021
               -4    -0.373    -0.373    -0.373    -0.373    -0.373    -0.373
               -2   -0.2141   -0.2141   -0.2141   -0.2141   -0.2141   -0.2141
                0   -0.0552   -0.0552   -0.0552   -0.0552   -0.0552   -0.0552
                2    0.1037    0.1037    0.1037    0.1037    0.1037    0.1037
                4    0.2626    0.2626    0.2626    0.2626    0.2626    0.2626
                6    0.4215    0.4215    0.4215    0.4215    0.4215    0.4215
                8    0.5804    0.5804    0.5804    0.5804    0.5804    0.5804
               10    0.7369    0.7383    0.7388     0.739    0.7391    0.7392
               12    0.8368     0.845     0.849    0.8514    0.8532    0.8554
               14    0.8557    0.8715    0.8795    0.8842    0.8876    0.8921
               16    0.7741    0.7964    0.8081    0.8152    0.8205    0.8275
               18    0.6424     0.663    0.6741    0.6808     0.686    0.6928
               20    0.5329    0.5467    0.5543     0.559    0.5626    0.5674
               22    0.4647    0.4703    0.4734    0.4754    0.4769    0.4789
               24    0.4576    0.4592    0.4602    0.4608    0.4612    0.4619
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
                 -8     1.057
                 -4     1.057
                  0     1.082
                  2     1.088
                  4     1.094
                  6     1.094
                  8     1.094
                 10     1.088
                 12     1.084
                 14     1.083
                 16     1.086
                 18     1.091
                 20     1.094
                 25     1.094
                 30     1.094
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
                     -8     4.913
                     -4     4.913
                      0     4.964
                      2     4.983
                      4     5.003
                      6     5.016
                      8      5.03
                     10     5.037
                     12     5.042
                     14     5.043
                     16      5.04
                     18     5.034
                     20     5.028
                     25      5.02
                     30      5.02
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
                  -16    0.2292    0.2279    0.2222    0.2153    0.2092    0.2024
                  -14    0.2046    0.2026    0.1966    0.1895    0.1831     0.176
                  -12    0.1789    0.1759    0.1693     0.162    0.1556    0.1484
                  -10     0.152    0.1477    0.1403    0.1319    0.1245    0.1161
                   -8    0.1223    0.1158    0.1067   0.09779   0.09066   0.08336
                   -6   0.08503   0.07986   0.07311   0.06695   0.06219   0.05751
                   -4   0.05655   0.05302   0.04962   0.04703   0.04521   0.04344
                   -2   0.04317   0.04105   0.03931    0.0379   0.03695   0.03602
                    0   0.03758   0.03583   0.03455   0.03364   0.03301   0.03227
                    2   0.03811   0.03628   0.03498   0.03401   0.03324   0.03235
                    4   0.04126   0.03902   0.03761   0.03666   0.03597   0.03521
                    6   0.04615   0.04367   0.04217   0.04115    0.0404   0.03962
                    8   0.05273   0.05061   0.04915   0.04802   0.04715   0.04621
                   10    0.0622   0.06043    0.0589   0.05752   0.05639   0.05517
                   12   0.07456   0.07305   0.07134   0.06962   0.06817   0.06657
                   14   0.08915   0.08774   0.08578   0.08372   0.08197   0.08003
                   16    0.1105    0.1081    0.1049    0.1021   0.09988   0.09762
                   18    0.1361    0.1336    0.1303    0.1272    0.1248    0.1223
                   20    0.1708    0.1658    0.1606    0.1579     0.156     0.154
                   22    0.2016    0.2009    0.1979    0.1949    0.1928    0.1912
                   24    0.2293    0.2294    0.2292    0.2286    0.2277    0.2268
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
                     -8   -0.1549
                     -4   -0.1549
                      0   -0.1625
                      2   -0.1619
                      4   -0.1613
                      6   -0.1562
                      8   -0.1511
                     10   -0.1414
                     12   -0.1347
                     14   -0.1328
                     16   -0.1372
                     18   -0.1453
                     20   -0.1519
                     25   -0.1546
                     30   -0.1546
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2723
                     -4   -0.2723
                      0   -0.1768
                      2   -0.1287
                      4  -0.08047
                      6   -0.0321
                      8   0.01628
                     10   0.06447
                     12   0.09801
                     14    0.1073
                     16   0.08556
                     18   0.04479
                     20  0.008336
                     25  -0.01742
                     30  -0.01742
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.03742
                     -4   0.03742
                      0   0.05405
                      2   0.06224
                      4   0.07042
                      6   0.07844
                      8   0.08645
                     10   0.09423
                     12   0.09964
                     14    0.1011
                     16   0.09763
                     18   0.09105
                     20   0.08513
                     25   0.08087
                     30   0.08087
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.07668
                     -4   0.07668
                      0   0.06027
                      2   0.05207
                      4   0.04387
                      6   0.03584
                      8   0.02781
                     10   0.02012
                     12   0.01476
                     14   0.01329
                     16   0.01675
                     18   0.02326
                     20   0.02913
                     25    0.0334
                     30    0.0334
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
                     -8 -0.007801
                     -4 -0.007801
                      0  -0.03695
                      2  -0.05144
                      4  -0.06592
                      6  -0.08025
                      8  -0.09457
                     10   -0.1086
                     12   -0.1184
                     14   -0.1211
                     16   -0.1148
                     18   -0.1029
                     20  -0.09222
                     25  -0.08459
                     30  -0.08459
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4944
                     -4   -0.4944
                      0   -0.5086
                      2   -0.5145
                      4   -0.5204
                      6    -0.525
                      8   -0.5296
                     10    -0.533
                     12   -0.5353
                     14   -0.5359
                     16   -0.5344
                     18   -0.5316
                     20   -0.5289
                     25   -0.5264
                     30   -0.5264
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.05945
                     -4  -0.05945
                      0   -0.0109
                      2    0.0134
                      4    0.0377
                      6   0.06191
                      8   0.08613
                     10    0.1101
                     12    0.1267
                     14    0.1313
                     16    0.1205
                     18    0.1003
                     20   0.08215
                     25   0.06926
                     30   0.06926
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8     0.257
                     -4     0.257
                      0     0.267
                      2    0.2701
                      4    0.2732
                      6    0.2744
                      8    0.2755
                     10    0.2746
                     12    0.2741
                     14    0.2739
                     16    0.2743
                     18     0.275
                     20    0.2753
                     25    0.2747
                     30    0.2747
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
                  -90    0.3532    0.3532    0.3532    0.3532    0.3532    0.3532
                  -60    0.3058    0.3058    0.3058    0.3058    0.3058    0.3058
                  -40     0.227     0.227     0.227     0.227     0.227     0.227
                  -30    0.1766    0.1766    0.1766    0.1766    0.1766    0.1766
                  -16    0.1067    0.1216    0.1206    0.1131    0.1051   0.09491
                  -14   0.09006    0.1026    0.1023    0.0965   0.08995    0.0811
                  -12   0.07534   0.08517   0.08493   0.07975   0.07318   0.06314
                  -10   0.06034   0.06579   0.06272   0.05484   0.04702   0.03739
                   -8   0.03816   0.03921   0.03719   0.03465   0.03248    0.0309
                   -6   0.02826   0.03216   0.03602   0.03723   0.03673   0.03461
                   -4   0.03193   0.03193   0.03193   0.03193   0.03193   0.03193
                   -2    0.0214    0.0214    0.0214    0.0214    0.0214    0.0214
                    0   0.01087   0.01087   0.01087   0.01087   0.01087   0.01087
                    2 0.0003333 0.0003333 0.0003333 0.0003333 0.0003333 0.0003333
                    4   -0.0102   -0.0102   -0.0102   -0.0102   -0.0102   -0.0102
                    6  -0.02073  -0.02073  -0.02073  -0.02073  -0.02073  -0.02073
                    8  -0.03126  -0.03126  -0.03126  -0.03126  -0.03126  -0.03126
                   10  -0.03456  -0.03852  -0.03911  -0.03839  -0.03745  -0.03631
                   12  -0.03904  -0.04617  -0.04713  -0.04565  -0.04383  -0.04168
                   14  -0.04229  -0.05279  -0.05476  -0.05314  -0.05082  -0.04807
                   16  -0.05236  -0.06279  -0.06418  -0.06194  -0.05914  -0.05588
                   18  -0.07347  -0.08058   -0.0808   -0.0784  -0.07571  -0.07252
                   20   -0.1047   -0.1029   -0.1024   -0.1002  -0.09814  -0.09602
                   22   -0.1275   -0.1291   -0.1283   -0.1248   -0.1235   -0.1225
                   24   -0.1427   -0.1433   -0.1432   -0.1427    -0.142    -0.141
                   30   -0.1766   -0.1766   -0.1766   -0.1766   -0.1766   -0.1766
                   40    -0.227    -0.227    -0.227    -0.227    -0.227    -0.227
                   60   -0.3058   -0.3058   -0.3058   -0.3058   -0.3058   -0.3058
                   90   -0.3532   -0.3532   -0.3532   -0.3532   -0.3532   -0.3532
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.675
                     -4    -1.675
                      0     -1.73
                      2    -1.754
                      4    -1.777
                      6    -1.796
                      8    -1.815
                     10     -1.83
                     12     -1.84
                     14    -1.843
                     16    -1.836
                     18    -1.824
                     20    -1.812
                     25    -1.802
                     30    -1.802
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4554
                     -4   -0.4554
                      0   -0.4749
                      2   -0.4818
                      4   -0.4886
                      6   -0.4924
                      8   -0.4962
                     10   -0.4969
                     12   -0.4973
                     14   -0.4974
                     16   -0.4971
                     18   -0.4966
                     20   -0.4956
                     25   -0.4936
                     30   -0.4936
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
                     -8   0.04372
                     -4   0.03944
                      0    0.0262
                      2   0.02162
                      4   0.01846
                      6   0.01667
                      8   0.01629
                     10   0.01729
                     12   0.01882
                     14   0.01936
                     16   0.01817
                     18   0.01671
                     20   0.01625
                     25    0.0164
                     30    0.0164
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1012
                     -4    0.1012
                      0   0.03122
                      2 -0.003861
                      4  -0.03894
                      6  -0.07393
                      8   -0.1089
                     10   -0.1435
                     12   -0.1676
                     14   -0.1743
                     16   -0.1587
                     18   -0.1294
                     20   -0.1032
                     25  -0.08455
                     30  -0.08455
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01732
                     -4  -0.01732
                      0  -0.01747
                      2  -0.01726
                      4  -0.01704
                      6  -0.01668
                      8  -0.01632
                     10    -0.014
                     12  -0.01238
                     14  -0.01194
                     16  -0.01298
                     18  -0.01495
                     20  -0.01638
                     25  -0.01657
                     30  -0.01657
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01541
                     -4  -0.01541
                      0 -0.006025
                      2 -0.001244
                      4  0.003536
                      6  0.008312
                      8   0.01309
                     10   0.01775
                     12     0.021
                     14   0.02189
                     16   0.01979
                     18   0.01585
                     20    0.0123
                     25   0.00976
                     30   0.00976
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
