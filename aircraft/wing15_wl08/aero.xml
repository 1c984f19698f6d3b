<?xml version="1.0"?>
<!--
  wing15_wl08 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.33 m^2, winglets 0.08 m / 0.01 m^2, elevons 20% chord from 0.15 m, 0.799 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.2016 m aft of the root leading edge (vortex-lattice neutral
  point 0.2175 m minus a 7% static margin of the 0.2281 m MAC).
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
              -16   -0.5971   -0.6193   -0.6312   -0.6378   -0.6429   -0.6456
              -14   -0.5544   -0.5771   -0.5912   -0.6003   -0.6074   -0.6116
              -12   -0.5184   -0.5416   -0.5577   -0.5692   -0.5786   -0.5866
              -10   -0.4895   -0.5145   -0.5353   -0.5546   -0.5726   -0.5926
               -8   -0.4777    -0.509   -0.5382   -0.5623   -0.5809   -0.5934
               -6   -0.4759   -0.4947   -0.5037   -0.5044   -0.5027   -0.5002
               -4   -0.3714   -0.3714   -0.3714   -0.3714   -0.3714   -0.3714
               -2   -0.2133   -0.2133   -0.2133   -0.2133   -0.2133   -0.2133
                0  -0.05514  -0.05514  -0.05514  -0.05514  -0.05514  -0.05514
                2     0.103     0.103     0.103     0.103     0.103     0.103
                4    0.2611    0.2611    0.2611    0.2611    0.2611    0.2611
                6    0.4193    0.4193    0.4193    0.4193    0.4193    0.4193
                8    0.5774    0.5774    0.5774    0.5774    0.5774    0.5774
               10    0.7337    0.7349    0.7353    0.7354    0.7355    0.7355
               12    0.8352    0.8432    0.8472    0.8495    0.8512    0.8534
               14    0.8565    0.8721    0.8799    0.8844    0.8878    0.8922
               16    0.7775    0.7998    0.8115    0.8185    0.8238    0.8308
               18    0.6464    0.6671    0.6783    0.6851    0.6903    0.6972
               20    0.5358    0.5498    0.5576    0.5623     0.566    0.5709
               22    0.4659    0.4717    0.4749    0.4769    0.4785    0.4805
               24     0.458    0.4597    0.4606    0.4612    0.4617    0.4624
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
                 -8     1.584
                 -4     1.584
                  0     1.615
                  2     1.621
                  4     1.627
                  6     1.624
                  8     1.621
                 10     1.608
                 12     1.599
                 14     1.597
                 16     1.602
                 18     1.613
                 20     1.621
                 25     1.623
                 30     1.623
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
                     -8     4.933
                     -4     4.933
                      0     4.976
                      2     4.992
                      4     5.007
                      6     5.016
                      8     5.026
                     10     5.028
                     12      5.03
                     14      5.03
                     16     5.029
                     18     5.027
                     20     5.024
                     25     5.019
                     30     5.019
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
                  -16    0.2288    0.2283    0.2228    0.2158    0.2096    0.2026
                  -14    0.2042     0.203    0.1972    0.1899    0.1834    0.1761
                  -12    0.1784    0.1762    0.1698    0.1622    0.1557    0.1486
                  -10    0.1515     0.148    0.1407    0.1323    0.1249    0.1163
                   -8     0.122    0.1161     0.107   0.09782   0.09061   0.08345
                   -6   0.08436   0.08002   0.07348   0.06697    0.0617   0.05702
                   -4   0.05601   0.05278   0.04954   0.04692   0.04511   0.04333
                   -2   0.04265   0.04079   0.03908   0.03758   0.03666   0.03577
                    0    0.0371   0.03541   0.03417   0.03331   0.03267   0.03197
                    2   0.03767    0.0359   0.03462   0.03368   0.03293   0.03206
                    4   0.04104   0.03883   0.03746   0.03654   0.03587   0.03513
                    6   0.04619   0.04375   0.04231   0.04131    0.0406   0.03985
                    8   0.05315   0.05112   0.04972    0.0486   0.04774   0.04682
                   10   0.06314    0.0615   0.06002   0.05863   0.05751    0.0563
                   12   0.07613   0.07482   0.07317   0.07142   0.06995   0.06833
                   14   0.09125   0.09015   0.08831   0.08623   0.08444   0.08248
                   16    0.1126    0.1106    0.1077    0.1048    0.1025    0.1003
                   18    0.1376    0.1354    0.1323    0.1292    0.1268    0.1244
                   20    0.1704    0.1666    0.1617    0.1588     0.157    0.1551
                   22    0.2015    0.2007    0.1977    0.1951    0.1931    0.1915
                   24    0.2293    0.2294    0.2293    0.2285    0.2276    0.2268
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
                     -8   -0.0664
                     -4   -0.0664
                      0  -0.07524
                      2  -0.07532
                      4   -0.0754
                      6  -0.07096
                      8  -0.06653
                     10  -0.05766
                     12  -0.05137
                     14  -0.04953
                     16  -0.05337
                     18  -0.06086
                     20  -0.06709
                     25  -0.06953
                     30  -0.06953
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2063
                     -4   -0.2063
                      0   -0.1155
                      2  -0.06974
                      4  -0.02402
                      6   0.02176
                      8   0.06753
                     10    0.1131
                     12    0.1454
                     14    0.1548
                     16    0.1351
                     18   0.09664
                     20    0.0618
                     25   0.03658
                     30   0.03658
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.01064
                     -4   0.01064
                      0   0.02226
                      2   0.02802
                      4   0.03378
                      6   0.03945
                      8   0.04512
                     10   0.05068
                     12   0.05462
                     14   0.05577
                     16   0.05336
                     18   0.04867
                     20   0.04441
                     25   0.04129
                     30   0.04129
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.07412
                     -4   0.07412
                      0   0.04857
                      2     0.036
                      4   0.02343
                      6   0.01131
                      8 -0.0008051
                     10  -0.01222
                     12  -0.02031
                     14  -0.02268
                     16  -0.01773
                     18 -0.008103
                     20 0.0007134
                     25   0.00739
                     30   0.00739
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
                     -8   0.01101
                     -4   0.01101
                      0  -0.01655
                      2  -0.03029
                      4  -0.04403
                      6  -0.05767
                      8   -0.0713
                     10  -0.08474
                     12  -0.09426
                     14  -0.09704
                     16  -0.09122
                     18  -0.07989
                     20  -0.06959
                     25  -0.06208
                     30  -0.06208
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.4866
                     -4   -0.4866
                      0   -0.4994
                      2   -0.5046
                      4   -0.5097
                      6   -0.5137
                      8   -0.5176
                     10   -0.5203
                     12   -0.5222
                     14   -0.5228
                     16   -0.5216
                     18   -0.5193
                     20   -0.5171
                     25    -0.515
                     30    -0.515
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06538
                     -4  -0.06538
                      0  -0.01814
                      2  0.005532
                      4    0.0292
                      6    0.0528
                      8    0.0764
                     10   0.09976
                     12    0.1163
                     14    0.1212
                     16    0.1111
                     18   0.09134
                     20   0.07344
                     25   0.06044
                     30   0.06044
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8     0.345
                     -4     0.345
                      0    0.3573
                      2    0.3607
                      4    0.3641
                      6    0.3647
                      8    0.3653
                     10     0.363
                     12    0.3615
                     14     0.361
                     16     0.362
                     18    0.3639
                     20    0.3652
                     25    0.3649
                     30    0.3649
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
                  -90    0.3573    0.3573    0.3573    0.3573    0.3573    0.3573
                  -60    0.3094    0.3094    0.3094    0.3094    0.3094    0.3094
                  -40    0.2297    0.2297    0.2297    0.2297    0.2297    0.2297
                  -30    0.1786    0.1786    0.1786    0.1786    0.1786    0.1786
                  -16    0.1163    0.1294    0.1271    0.1186    0.1105    0.1003
                  -14   0.09872    0.1099    0.1085    0.1017   0.09491   0.08603
                  -12   0.08297   0.09193   0.09064   0.08449    0.0777   0.06775
                  -10    0.0669   0.07208   0.06834   0.05996   0.05216   0.04283
                   -8    0.0444   0.04569   0.04281   0.03901   0.03621    0.0346
                   -6   0.03176   0.03558   0.03758   0.03754   0.03682   0.03482
                   -4   0.03199   0.03199   0.03199   0.03199   0.03199   0.03199
                   -2   0.02134   0.02134   0.02134   0.02134   0.02134   0.02134
                    0   0.01068   0.01068   0.01068   0.01068   0.01068   0.01068
                    2 3.157e-05 3.157e-05 3.157e-05 3.157e-05 3.157e-05 3.157e-05
                    4  -0.01062  -0.01062  -0.01062  -0.01062  -0.01062  -0.01062
                    6  -0.02127  -0.02127  -0.02127  -0.02127  -0.02127  -0.02127
                    8  -0.03193  -0.03193  -0.03193  -0.03193  -0.03193  -0.03193
                   10   -0.0362  -0.03958     -0.04  -0.03924  -0.03832  -0.03724
                   12  -0.04156  -0.04764  -0.04829  -0.04677  -0.04501  -0.04298
                   14  -0.04573  -0.05457  -0.05594  -0.05415  -0.05193  -0.04936
                   16  -0.05578  -0.06439  -0.06515  -0.06275  -0.06005  -0.05697
                   18  -0.07584  -0.08136  -0.08116   -0.0788  -0.07629  -0.07333
                   20   -0.1057   -0.1038   -0.1029   -0.1007  -0.09871  -0.09676
                   22   -0.1295   -0.1307   -0.1295   -0.1261   -0.1248   -0.1237
                   24   -0.1446   -0.1451   -0.1449   -0.1444   -0.1435   -0.1427
                   30   -0.1786   -0.1786   -0.1786   -0.1786   -0.1786   -0.1786
                   40   -0.2297   -0.2297   -0.2297   -0.2297   -0.2297   -0.2297
                   60   -0.3094   -0.3094   -0.3094   -0.3094   -0.3094   -0.3094
                   90   -0.3573   -0.3573   -0.3573   -0.3573   -0.3573   -0.3573
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.674
                     -4    -1.674
                      0    -1.721
                      2     -1.74
                      4     -1.76
                      6    -1.775
                      8     -1.79
                     10    -1.801
                     12    -1.808
                     14     -1.81
                     16    -1.806
                     18    -1.797
                     20    -1.788
                     25     -1.78
                     30     -1.78
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -0.582
                     -4    -0.582
                      0   -0.6059
                      2   -0.6137
                      4   -0.6215
                      6   -0.6251
                      8   -0.6286
                     10   -0.6277
                     12   -0.6272
                     14    -0.627
                     16   -0.6273
                     18    -0.628
                     20   -0.6281
                     25   -0.6262
                     30   -0.6262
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
                     -8   0.02513
                     -4    0.0209
                      0   0.01181
                      2  0.009328
                      4  0.008246
                      6  0.008544
                      8   0.01024
                     10   0.01332
                     12   0.01635
                     14   0.01736
                     16    0.0153
                     18   0.01205
                     20  0.009949
                     25  0.008939
                     30  0.008939
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.08808
                     -4   0.08808
                      0   0.02118
                      2  -0.01232
                      4  -0.04582
                      6  -0.07921
                      8   -0.1126
                     10   -0.1457
                     12   -0.1691
                     14   -0.1759
                     16   -0.1616
                     18   -0.1337
                     20   -0.1084
                     25  -0.09002
                     30  -0.09002
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01131
                     -4  -0.01131
                      0  -0.01142
                      2  -0.01117
                      4  -0.01092
                      6  -0.01052
                      8  -0.01011
                     10 -0.007632
                     12 -0.005872
                     14 -0.005358
                     16 -0.006433
                     18 -0.008527
                     20  -0.01016
                     25  -0.01039
                     30  -0.01039
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.0153
                     -4   -0.0153
                      0 -0.003213
                      2  0.002841
                      4  0.008894
                      6   0.01484
                      8   0.02078
                     10   0.02649
                     12   0.03053
                     14   0.03172
                     16   0.02924
                     18   0.02443
                     20   0.02004
                     25   0.01676
                     30   0.01676
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
