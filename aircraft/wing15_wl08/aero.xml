<?xml version="1.0"?>
<!--
  wing15_wl08 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.08 m / 0.01 m^2, elevons 20% chord from 0.15 m, 0.799 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2009 m aft of the root leading edge (vortex-lattice neutral
  point 0.2169 m minus a 7% static margin of the 0.2281 m MAC).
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
              -16   -0.5958   -0.6181   -0.6299   -0.6366   -0.6417   -0.6444
              -14   -0.5534   -0.5761   -0.5901   -0.5993   -0.6064   -0.6106
              -12   -0.5175   -0.5408   -0.5568   -0.5684   -0.5779   -0.5861
              -10   -0.4889   -0.5141   -0.5348   -0.5544   -0.5726   -0.5926
               -8   -0.4776    -0.509   -0.5381    -0.562     -0.58   -0.5924
               -6    -0.475   -0.4936   -0.5024   -0.5023   -0.5006   -0.4982
               -4   -0.3695   -0.3695   -0.3695   -0.3695   -0.3695   -0.3695
               -2   -0.2117   -0.2117   -0.2117   -0.2117   -0.2117   -0.2117
                0  -0.05389  -0.05389  -0.05389  -0.05389  -0.05389  -0.05389
                2    0.1039    0.1039    0.1039    0.1039    0.1039    0.1039
                4    0.2618    0.2618    0.2618    0.2618    0.2618    0.2618
                6    0.4196    0.4196    0.4196    0.4196    0.4196    0.4196
                8    0.5774    0.5774    0.5774    0.5774    0.5774    0.5774
               10    0.7335    0.7346     0.735    0.7351    0.7352    0.7352
               12    0.8351     0.843     0.847    0.8493     0.851    0.8532
               14    0.8566    0.8721    0.8799    0.8845    0.8878    0.8922
               16    0.7779    0.8002    0.8119    0.8189    0.8242    0.8312
               18    0.6469    0.6676    0.6789    0.6857    0.6909    0.6978
               20    0.5362    0.5503     0.558    0.5628    0.5664    0.5713
               22    0.4661    0.4719    0.4751    0.4771    0.4787    0.4808
               24     0.458    0.4597    0.4607    0.4613    0.4618    0.4624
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
                 -8     1.509
                 -4     1.509
                  0     1.579
                  2       1.6
                  4     1.621
                  6     1.631
                  8     1.641
                 10     1.642
                 12     1.643
                 14     1.643
                 16     1.643
                 18     1.642
                 20      1.64
                 25     1.634
                 30     1.634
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
                     -8     4.973
                     -4     4.973
                      0     5.003
                      2     5.012
                      4     5.021
                      6     5.024
                      8     5.026
                     10     5.023
                     12     5.021
                     14      5.02
                     16     5.021
                     18     5.024
                     20     5.026
                     25     5.024
                     30     5.024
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
                  -16    0.2282    0.2277    0.2222    0.2152     0.209     0.202
                  -14    0.2037    0.2024    0.1966    0.1893    0.1828    0.1755
                  -12    0.1779    0.1756    0.1692    0.1617    0.1552     0.148
                  -10     0.151    0.1474    0.1402    0.1318    0.1243    0.1157
                   -8    0.1214    0.1156    0.1064   0.09728   0.09012   0.08299
                   -6   0.08389   0.07958   0.07307   0.06653   0.06128   0.05674
                   -4   0.05581   0.05259   0.04937   0.04679   0.04498   0.04322
                   -2   0.04256   0.04071     0.039   0.03751    0.0366    0.0357
                    0   0.03708   0.03539   0.03416   0.03329   0.03265   0.03195
                    2   0.03768   0.03591   0.03464   0.03369   0.03295   0.03207
                    4   0.04106   0.03885   0.03747   0.03655   0.03588   0.03514
                    6   0.04621   0.04377   0.04232   0.04133   0.04061   0.03986
                    8   0.05315   0.05112   0.04972    0.0486   0.04774   0.04682
                   10   0.06312   0.06148      0.06   0.05861   0.05749   0.05628
                   12   0.07608   0.07476   0.07312   0.07137   0.06989   0.06828
                   14   0.09115   0.09005   0.08821   0.08614   0.08435    0.0824
                   16    0.1125    0.1105    0.1075    0.1046    0.1024    0.1001
                   18    0.1375    0.1353    0.1322    0.1291    0.1267    0.1242
                   20    0.1702    0.1664    0.1616    0.1587    0.1569     0.155
                   22    0.2015    0.2007    0.1976     0.195     0.193    0.1915
                   24    0.2293    0.2294    0.2292    0.2285    0.2276    0.2268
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
                     -8  -0.08587
                     -4  -0.08587
                      0  -0.09023
                      2  -0.08794
                      4  -0.08565
                      6  -0.07881
                      8  -0.07198
                     10  -0.06075
                     12  -0.05278
                     14  -0.05043
                     16  -0.05527
                     18  -0.06475
                     20  -0.07282
                     25   -0.0766
                     30   -0.0766
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.1858
                     -4   -0.1858
                      0  -0.09865
                      2  -0.05484
                      4  -0.01102
                      6   0.03283
                      8   0.07667
                     10    0.1203
                     12    0.1512
                     14    0.1604
                     16    0.1415
                     18    0.1047
                     20   0.07129
                     25   0.04699
                     30   0.04699
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.02237
                     -4   0.02237
                      0   0.03106
                      2   0.03532
                      4   0.03959
                      6   0.04376
                      8   0.04793
                     10   0.05198
                     12   0.05485
                     14    0.0557
                     16   0.05395
                     18   0.05053
                     20   0.04742
                     25   0.04511
                     30   0.04511
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.04847
                     -4   0.04847
                      0   0.03646
                      2   0.03011
                      4   0.02375
                      6   0.01716
                      8   0.01057
                     10  0.003886
                     12 -0.0008636
                     14  -0.00226
                     16 0.0006235
                     18  0.006265
                     20   0.01138
                     25   0.01503
                     30   0.01503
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
                     -8   0.01261
                     -4   0.01261
                      0  -0.02167
                      2  -0.03876
                      4  -0.05585
                      6   -0.0728
                      8  -0.08975
                     10   -0.1065
                     12   -0.1183
                     14   -0.1218
                     16   -0.1146
                     18   -0.1005
                     20  -0.08767
                     25  -0.07828
                     30  -0.07828
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -0.487
                     -4    -0.487
                      0   -0.4955
                      2   -0.4986
                      4   -0.5016
                      6   -0.5034
                      8   -0.5053
                     10   -0.5058
                     12   -0.5063
                     14   -0.5064
                     16   -0.5061
                     18   -0.5056
                     20    -0.505
                     25    -0.504
                     30    -0.504
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06246
                     -4  -0.06246
                      0  -0.01385
                      2   0.01049
                      4   0.03482
                      6   0.05908
                      8   0.08333
                     10    0.1073
                     12    0.1244
                     14    0.1294
                     16    0.1191
                     18   0.09879
                     20   0.08035
                     25   0.06691
                     30   0.06691
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.3166
                     -4    0.3166
                      0    0.3444
                      2    0.3545
                      4    0.3646
                      6    0.3707
                      8    0.3768
                     10    0.3788
                     12    0.3802
                     14    0.3807
                     16    0.3798
                     18    0.3781
                     20    0.3761
                     25    0.3727
                     30    0.3727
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
                  -90    0.3609    0.3609    0.3609    0.3609    0.3609    0.3609
                  -60    0.3126    0.3126    0.3126    0.3126    0.3126    0.3126
                  -40     0.232     0.232     0.232     0.232     0.232     0.232
                  -30    0.1805    0.1805    0.1805    0.1805    0.1805    0.1805
                  -16    0.1144    0.1277    0.1254     0.117    0.1089   0.09875
                  -14   0.09699    0.1083    0.1069    0.1002   0.09343   0.08456
                  -12   0.08136   0.09042   0.08918   0.08308   0.07625   0.06622
                  -10   0.06536   0.07059   0.06687   0.05853   0.05084   0.04157
                   -8   0.04298   0.04446    0.0417   0.03811   0.03559   0.03405
                   -6   0.03082   0.03478   0.03681   0.03675   0.03601     0.034
                   -4   0.03098   0.03098   0.03098   0.03098   0.03098   0.03098
                   -2   0.02007   0.02007   0.02007   0.02007   0.02007   0.02007
                    0  0.009156  0.009156  0.009156  0.009156  0.009156  0.009156
                    2 -0.001756 -0.001756 -0.001756 -0.001756 -0.001756 -0.001756
                    4  -0.01267  -0.01267  -0.01267  -0.01267  -0.01267  -0.01267
                    6  -0.02358  -0.02358  -0.02358  -0.02358  -0.02358  -0.02358
                    8  -0.03449  -0.03449  -0.03449  -0.03449  -0.03449  -0.03449
                   10  -0.03899  -0.04237  -0.04277  -0.04201  -0.04109     -0.04
                   12  -0.04454  -0.05062  -0.05127  -0.04974  -0.04797  -0.04592
                   14  -0.04884   -0.0577  -0.05907  -0.05727  -0.05506  -0.05248
                   16  -0.05862  -0.06728  -0.06806  -0.06566  -0.06297  -0.05992
                   18  -0.07806  -0.08366  -0.08351  -0.08117  -0.07866  -0.07573
                   20    -0.107   -0.1052   -0.1047   -0.1025   -0.1005   -0.0986
                   22   -0.1308   -0.1321   -0.1309   -0.1275   -0.1262   -0.1252
                   24    -0.146   -0.1466   -0.1464   -0.1458    -0.145   -0.1442
                   30   -0.1805   -0.1805   -0.1805   -0.1805   -0.1805   -0.1805
                   40    -0.232    -0.232    -0.232    -0.232    -0.232    -0.232
                   60   -0.3126   -0.3126   -0.3126   -0.3126   -0.3126   -0.3126
                   90   -0.3609   -0.3609   -0.3609   -0.3609   -0.3609   -0.3609
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.668
                     -4    -1.668
                      0    -1.705
                      2    -1.719
                      4    -1.734
                      6    -1.744
                      8    -1.754
                     10     -1.76
                     12    -1.765
                     14    -1.766
                     16    -1.763
                     18    -1.758
                     20    -1.753
                     25    -1.747
                     30    -1.747
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5245
                     -4   -0.5245
                      0   -0.5838
                      2   -0.6063
                      4   -0.6288
                      6   -0.6437
                      8   -0.6586
                     10   -0.6656
                     12   -0.6706
                     14    -0.672
                     16    -0.669
                     18   -0.6631
                     20   -0.6568
                     25   -0.6485
                     30   -0.6485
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
                     -8   0.02831
                     -4   0.02404
                      0   0.01449
                      2   0.01177
                      4   0.01043
                      6   0.01047
                      8    0.0119
                     10    0.0147
                     12   0.01754
                     14   0.01851
                     16   0.01658
                     18   0.01354
                     20   0.01165
                     25   0.01078
                     30   0.01078
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.08375
                     -4   0.08375
                      0   0.01736
                      2  -0.01588
                      4  -0.04912
                      6  -0.08225
                      8   -0.1154
                     10   -0.1482
                     12   -0.1715
                     14   -0.1783
                     16   -0.1642
                     18   -0.1365
                     20   -0.1113
                     25  -0.09294
                     30  -0.09294
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01136
                     -4  -0.01136
                      0  -0.01147
                      2  -0.01122
                      4  -0.01097
                      6  -0.01057
                      8  -0.01016
                     10 -0.007681
                     12 -0.005916
                     14 -0.005397
                     16 -0.006468
                     18 -0.008565
                     20  -0.01021
                     25  -0.01044
                     30  -0.01044
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.02341
                     -4   0.02341
                      0   0.01189
                      2   0.01297
                      4   0.01406
                      6   0.02197
                      8   0.02988
                     10   0.04443
                     12   0.05478
                     14   0.05782
                     16   0.05154
                     18   0.03925
                     20   0.02891
                     25   0.02452
                     30   0.02452
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
