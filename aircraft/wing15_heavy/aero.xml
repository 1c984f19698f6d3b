<?xml version="1.0"?>
<!--
  wing15_heavy aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Geometry: S 0.297 m^2, winglets 0.12 m / 0.015 m^2, elevons 20% chord from 0.15 m, 0.9 kg (3S1P), margin 7%.
  Moment reference = CG at x 0.1981 m aft of the root leading edge (vortex-lattice neutral
  point 0.2125 m minus a 7% static margin of the 0.2053 m MAC).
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
              -16   -0.6015   -0.6222   -0.6376   -0.6453   -0.6503   -0.6554
              -14   -0.5575   -0.5776   -0.5943   -0.6042   -0.6115   -0.6188
              -12     -0.52   -0.5397   -0.5577   -0.5696   -0.5789   -0.5888
              -10   -0.4892   -0.5095   -0.5299   -0.5462   -0.5621   -0.5827
               -8   -0.4736   -0.4979   -0.5253   -0.5499   -0.5707   -0.5931
               -6   -0.4759   -0.4933   -0.5082   -0.5161    -0.517   -0.5154
               -4   -0.3818   -0.3818   -0.3818   -0.3818   -0.3818   -0.3818
               -2   -0.2193   -0.2193   -0.2193   -0.2193   -0.2193   -0.2193
                0  -0.05686  -0.05686  -0.05686  -0.05686  -0.05686  -0.05686
                2    0.1056    0.1056    0.1056    0.1056    0.1056    0.1056
                4    0.2681    0.2681    0.2681    0.2681    0.2681    0.2681
                6    0.4306    0.4306    0.4306    0.4306    0.4306    0.4306
                8     0.593     0.593     0.593     0.593     0.593     0.593
               10    0.7485    0.7515    0.7527    0.7534    0.7537    0.7541
               12    0.8366    0.8477    0.8532    0.8565    0.8586     0.861
               14    0.8396    0.8602    0.8707    0.8771    0.8811    0.8858
               16    0.7442    0.7706    0.7847    0.7935    0.7992    0.8058
               18     0.613    0.6359    0.6484    0.6565    0.6616    0.6678
               20    0.5128    0.5274    0.5356    0.5409    0.5444    0.5485
               22    0.4565    0.4622    0.4655    0.4676     0.469    0.4707
               24    0.4552    0.4568    0.4577    0.4584    0.4588    0.4593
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
                 -8      1.64
                 -4      1.64
                  0     1.673
                  2     1.685
                  4     1.696
                  6       1.7
                  8     1.703
                 10     1.698
                 12     1.695
                 14     1.695
                 16     1.697
                 18     1.702
                 20     1.702
                 25       1.7
                 30       1.7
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
                     -8     4.988
                     -4     4.988
                      0     5.037
                      2     5.057
                      4     5.077
                      6     5.092
                      8     5.107
                     10     5.116
                     12     5.122
                     14     5.123
                     16     5.118
                     18      5.11
                     20     5.102
                     25     5.095
                     30     5.095
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="DRAG">
      <!-- Profile and induced drag (AeroBuildup) + 0.0170 off-wing parasitic + 0.0055 surface finish; elevon deflection drag
           0.1375 per rad^2 (NeuralFoil section, elevon-span share). -->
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
                  -16     0.229    0.2312    0.2284    0.2227    0.2166    0.2092
                  -14    0.2049    0.2062     0.203    0.1971    0.1908     0.183
                  -12    0.1796    0.1798    0.1758    0.1695     0.163    0.1552
                  -10    0.1531    0.1519    0.1471    0.1402     0.133     0.124
                   -8    0.1245    0.1212    0.1143    0.1057   0.09776   0.08893
                   -6   0.08602   0.08358   0.07824   0.07225   0.06673   0.06051
                   -4   0.05711   0.05459   0.05158    0.0488   0.04664   0.04447
                   -2   0.04386   0.04192   0.04037   0.03887   0.03767   0.03657
                    0   0.03838   0.03662   0.03525   0.03427   0.03353   0.03275
                    2   0.03898   0.03706   0.03567   0.03463   0.03382   0.03287
                    4   0.04234   0.03985   0.03824   0.03715   0.03637   0.03552
                    6   0.04724   0.04435   0.04266   0.04152   0.04068   0.03978
                    8   0.05337   0.05093   0.04943   0.04826   0.04732   0.04625
                   10   0.06231   0.06042   0.05903    0.0577   0.05652   0.05514
                   12   0.07407   0.07266   0.07129   0.06974   0.06824   0.06647
                   14   0.08845    0.0873   0.08581   0.08389   0.08203   0.07986
                   16    0.1106    0.1089    0.1063    0.1034    0.1009   0.09823
                   18    0.1375    0.1349    0.1322    0.1294    0.1268     0.124
                   20    0.1732    0.1705    0.1661    0.1611    0.1584     0.156
                   22    0.2013    0.2016    0.2005    0.1978    0.1956    0.1932
                   24    0.2292    0.2294    0.2294    0.2292    0.2287    0.2277
                   30      0.33      0.33      0.33      0.33      0.33      0.33
                   40    0.5258    0.5258    0.5258    0.5258    0.5258    0.5258
                   60      0.93      0.93      0.93      0.93      0.93      0.93
                   90      1.23      1.23      1.23      1.23      1.23      1.23
              </tableData>
            </table>
            <product> <value> 0.1375 </value> <property> aero/de-rad </property> <property> aero/de-rad </property> </product>
            <product> <value> 0.1375 </value> <property> aero/da-rad </property> <property> aero/da-rad </property> </product>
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
                     -8    -0.181
                     -4    -0.181
                      0   -0.1796
                      2   -0.1747
                      4   -0.1698
                      6   -0.1605
                      8   -0.1513
                     10   -0.1379
                     12   -0.1295
                     14    -0.128
                     16   -0.1352
                     18   -0.1466
                     20   -0.1546
                     25   -0.1585
                     30   -0.1585
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.2798
                     -4   -0.2798
                      0   -0.1831
                      2   -0.1344
                      4  -0.08562
                      6  -0.03666
                      8    0.0123
                     10   0.06039
                     12   0.09065
                     14   0.09591
                     16   0.07001
                     18   0.02898
                     20 -0.005005
                     25  -0.02609
                     30  -0.02609
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   0.04631
                     -4   0.04631
                      0   0.06059
                      2   0.06759
                      4   0.07458
                      6   0.08139
                      8   0.08821
                     10   0.09469
                     12   0.09877
                     14   0.09948
                     16   0.09599
                     18   0.09046
                     20    0.0858
                     25   0.08287
                     30   0.08287
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1038
                     -4    0.1038
                      0   0.08225
                      2   0.07652
                      4   0.07079
                      6   0.07024
                      8   0.06968
                     10   0.07424
                     12    0.0771
                     14    0.0776
                     16   0.07515
                     18   0.07126
                     20   0.06988
                     25   0.07012
                     30   0.07012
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
                     -8  0.009228
                     -4  0.009228
                      0  -0.02941
                      2  -0.04866
                      4  -0.06791
                      6  -0.08699
                      8   -0.1061
                     10   -0.1246
                     12   -0.1362
                     14   -0.1382
                     16   -0.1283
                     18   -0.1125
                     20  -0.09933
                     25  -0.09111
                     30  -0.09111
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.5178
                     -4   -0.5178
                      0   -0.5304
                      2   -0.5354
                      4   -0.5404
                      6   -0.5441
                      8   -0.5477
                     10     -0.55
                     12   -0.5515
                     14   -0.5517
                     16   -0.5505
                     18   -0.5485
                     20   -0.5464
                     25   -0.5448
                     30   -0.5448
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.06649
                     -4  -0.06649
                      0  -0.01438
                      2   0.01171
                      4    0.0378
                      6    0.0638
                      8    0.0898
                     10    0.1151
                     12    0.1311
                     14    0.1338
                     16    0.1202
                     18   0.09859
                     20   0.08061
                     25   0.06942
                     30   0.06942
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.3681
                     -4    0.3681
                      0    0.3814
                      2    0.3871
                      4    0.3928
                      6    0.3975
                      8    0.4021
                     10    0.4056
                     12    0.4078
                     14    0.4082
                     16    0.4063
                     18    0.4033
                     20    0.4005
                     25    0.3985
                     30    0.3985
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
                  -90    0.3505    0.3505    0.3505    0.3505    0.3505    0.3505
                  -60    0.3035    0.3035    0.3035    0.3035    0.3035    0.3035
                  -40    0.2253    0.2253    0.2253    0.2253    0.2253    0.2253
                  -30    0.1752    0.1752    0.1752    0.1752    0.1752    0.1752
                  -16    0.1173    0.1376    0.1423    0.1372    0.1293    0.1189
                  -14   0.09996    0.1166     0.121    0.1171    0.1109    0.1022
                  -12    0.0847   0.09767    0.1012   0.09803   0.09248   0.08389
                  -10   0.06975   0.07815   0.07927   0.07411   0.06647    0.0563
                   -8   0.04851   0.05111   0.05007   0.04632    0.0429   0.03928
                   -6   0.03424   0.03696    0.0401   0.04174   0.04181   0.04059
                   -4   0.03582   0.03582   0.03582   0.03582   0.03582   0.03582
                   -2   0.02483   0.02483   0.02483   0.02483   0.02483   0.02483
                    0   0.01384   0.01384   0.01384   0.01384   0.01384   0.01384
                    2  0.002847  0.002847  0.002847  0.002847  0.002847  0.002847
                    4 -0.008143 -0.008143 -0.008143 -0.008143 -0.008143 -0.008143
                    6  -0.01913  -0.01913  -0.01913  -0.01913  -0.01913  -0.01913
                    8  -0.03012  -0.03012  -0.03012  -0.03012  -0.03012  -0.03012
                   10   -0.0322  -0.03714  -0.03872  -0.03856  -0.03778  -0.03661
                   12  -0.03578  -0.04476  -0.04764  -0.04727  -0.04575  -0.04354
                   14  -0.03873  -0.05134  -0.05575  -0.05556  -0.05369  -0.05082
                   16  -0.05103  -0.06313  -0.06705  -0.06633  -0.06397  -0.06054
                   18  -0.07289   -0.0822  -0.08416  -0.08288  -0.08078  -0.07782
                   20   -0.1083   -0.1103   -0.1065   -0.1045   -0.1025   -0.1002
                   22   -0.1278   -0.1299   -0.1302    -0.129    -0.126   -0.1243
                   24    -0.142   -0.1427   -0.1429   -0.1427   -0.1423   -0.1414
                   30   -0.1752   -0.1752   -0.1752   -0.1752   -0.1752   -0.1752
                   40   -0.2253   -0.2253   -0.2253   -0.2253   -0.2253   -0.2253
                   60   -0.3035   -0.3035   -0.3035   -0.3035   -0.3035   -0.3035
                   90   -0.3505   -0.3505   -0.3505   -0.3505   -0.3505   -0.3505
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    -1.911
                     -4    -1.911
                      0    -1.975
                      2    -2.002
                      4    -2.029
                      6    -2.052
                      8    -2.074
                     10    -2.091
                     12    -2.102
                     14    -2.103
                     16    -2.094
                     18     -2.08
                     20    -2.066
                     25    -2.056
                     30    -2.056
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8   -0.6125
                     -4   -0.6125
                      0   -0.6423
                      2   -0.6564
                      4   -0.6706
                      6   -0.6837
                      8   -0.6968
                     10   -0.7085
                     12   -0.7158
                     14   -0.7171
                     16   -0.7108
                     18   -0.7009
                     20   -0.6922
                     25   -0.6865
                     30   -0.6865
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
                     -8   0.04652
                     -4   0.04297
                      0   0.02902
                      2   0.02412
                      4   0.02067
                      6   0.01861
                      8   0.01799
                     10   0.01877
                     12   0.01997
                     14   0.02023
                     16   0.01909
                     18    0.0181
                     20   0.01805
                     25   0.01836
                     30   0.01836
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8    0.1067
                     -4    0.1067
                      0   0.03325
                      2 -0.003541
                      4  -0.04033
                      6  -0.07702
                      8   -0.1137
                     10   -0.1495
                     12    -0.172
                     14   -0.1759
                     16   -0.1567
                     18   -0.1261
                     20   -0.1007
                     25  -0.08494
                     30  -0.08494
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.01852
                     -4  -0.01852
                      0  -0.01873
                      2  -0.01848
                      4  -0.01822
                      6   -0.0178
                      8  -0.01737
                     10  -0.01451
                     12  -0.01271
                     14   -0.0124
                     16  -0.01394
                     18  -0.01638
                     20  -0.01752
                     25  -0.01771
                     30  -0.01771
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-eff-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -8  -0.02373
                     -4  -0.02373
                      0 -0.009563
                      2 -0.006259
                      4 -0.002955
                      6 -0.003497
                      8 -0.004039
                     10 -0.008339
                     12  -0.01105
                     14  -0.01152
                     16   -0.0092
                     18 -0.005531
                     20 -0.003847
                     25 -0.003614
                     30 -0.003614
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
