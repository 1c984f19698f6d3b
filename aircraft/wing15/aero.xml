<?xml version="1.0"?>
<!--
  wing15 aerodynamics, WRITTEN BY aircraft/derive_wing15.py (AeroSandbox 4.2.10): do not edit,
  re-run the script. Geometry and method: the script's docstring and aircraft/README.md.
  Moment reference = CG at x 0.2027 m aft of the root leading edge (vortex-lattice neutral
  point 0.2187 m minus a 7% static margin of the 0.2281 m MAC).
  Forces in wind axes (lift, drag, side), moments in body axes; rates normalised with c/2V, b/2V.
  de > 0: elevons trailing edge down (nose down); da > 0: rolls right (right elevon up).
  Lift, drag and moment: rows alpha (deg), columns true airspeed (ft/s: 7, 9, 11, 13, 15, 18 m/s).
  Stability and control derivatives (per rad): tables against alpha (they vary with CL).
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
              -16   -0.5986   -0.6214   -0.6351   -0.6419   -0.6465   -0.6493
              -14    -0.553   -0.5768   -0.5932   -0.6029   -0.6097   -0.6142
              -12    -0.514    -0.539    -0.558   -0.5701   -0.5788   -0.5861
              -10   -0.4821   -0.5088   -0.5318   -0.5509   -0.5684   -0.5886
               -8   -0.4646   -0.4993   -0.5339   -0.5612    -0.581   -0.5989
               -6   -0.4703   -0.4955   -0.5117   -0.5121   -0.5106   -0.5083
               -4   -0.3782   -0.3782   -0.3782   -0.3782   -0.3782   -0.3782
               -2   -0.2188   -0.2188   -0.2188   -0.2188   -0.2188   -0.2188
                0   -0.0594   -0.0594   -0.0594   -0.0594   -0.0594   -0.0594
                2       0.1       0.1       0.1       0.1       0.1       0.1
                4    0.2595    0.2595    0.2595    0.2595    0.2595    0.2595
                6    0.4189    0.4189    0.4189    0.4189    0.4189    0.4189
                8    0.5783    0.5783    0.5783    0.5783    0.5783    0.5783
               10     0.725    0.7262    0.7241    0.7209    0.7182    0.7151
               12    0.8653    0.8692    0.8669    0.8623     0.858    0.8533
               14     0.985    0.9904    0.9899    0.9875    0.9851    0.9822
               16     1.088      1.09     1.085     1.081      1.08     1.081
               18     1.092     1.128      1.14     1.141     1.142     1.144
               20    0.8901    0.9738     1.064     1.133     1.156     1.171
               22    0.7036     0.709    0.7924    0.8735    0.9273    0.9912
               24    0.6603    0.6584    0.6566    0.6739    0.7402    0.7819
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
          <property> aero/de-rad </property>
          <table>
            <independentVar lookup="row"> aero/alpha-deg </independentVar>
            <tableData>
                 -4     1.614
                  0     1.644
                  4     1.658
                  8     1.657
                 12     1.641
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
                     -4     4.966
                      0     5.007
                      4     5.039
                      8      5.06
                     12      5.07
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
                  -16    0.2351    0.2331    0.2264    0.2187    0.2123    0.2052
                  -14    0.2102    0.2077    0.2008    0.1929    0.1862    0.1787
                  -12    0.1842    0.1807    0.1733    0.1652    0.1584    0.1512
                  -10    0.1568    0.1523    0.1444    0.1357     0.128    0.1192
                   -8    0.1279    0.1208    0.1104    0.1003   0.09268   0.08521
                   -6   0.08979   0.08386   0.07592   0.06859   0.06309   0.05795
                   -4   0.05816   0.05427   0.05036   0.04758   0.04559   0.04378
                   -2   0.04374   0.04156   0.03968   0.03814   0.03708    0.0361
                    0   0.03767   0.03591   0.03458   0.03371   0.03305   0.03228
                    2   0.03797   0.03617   0.03489   0.03393   0.03318   0.03228
                    4   0.04119   0.03895   0.03754    0.0366   0.03591   0.03515
                    6   0.04617   0.04365   0.04215   0.04113   0.04039   0.03961
                    8   0.05296   0.05078   0.04929   0.04814   0.04726   0.04631
                   10   0.06284   0.06093   0.05929   0.05785    0.0567   0.05546
                   12   0.07573     0.074    0.0721   0.07025   0.06873   0.06707
                   14   0.09092   0.08921   0.08694   0.08466    0.0828    0.0808
                   16    0.1115    0.1084    0.1044    0.1008   0.09824   0.09571
                   18    0.1338    0.1286    0.1231    0.1181    0.1143    0.1106
                   20     0.179    0.1645    0.1476    0.1366    0.1311    0.1263
                   22    0.2262    0.2214    0.1992    0.1801    0.1679    0.1569
                   24    0.2494    0.2489    0.2444    0.2332    0.2157    0.2031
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
                     -4   -0.1645
                      0   -0.1654
                      4   -0.1575
                      8   -0.1405
                     12   -0.1148
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4   -0.2753
                      0   -0.1817
                      4  -0.08734
                      8  0.007496
                     12    0.1023
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4   0.03024
                      0   0.04557
                      4   0.06068
                      8    0.0755
                     12   0.08994
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4    0.1417
                      0     0.114
                      4   0.08455
                      8   0.05381
                     12   0.02241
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
                     -4  0.009164
                      0  -0.02904
                      4   -0.0671
                      8   -0.1048
                     12   -0.1421
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4    -0.503
                      0   -0.5138
                      4   -0.5221
                      8   -0.5279
                     12   -0.5311
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4  -0.06647
                      0  -0.01517
                      4   0.03621
                      8   0.08741
                     12    0.1382
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4    0.3633
                      0    0.3743
                      4    0.3813
                      8    0.3842
                     12     0.383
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
                  -90    0.3512    0.3512    0.3512    0.3512    0.3512    0.3512
                  -60    0.3041    0.3041    0.3041    0.3041    0.3041    0.3041
                  -40    0.2257    0.2257    0.2257    0.2257    0.2257    0.2257
                  -30    0.1756    0.1756    0.1756    0.1756    0.1756    0.1756
                  -16    0.1322    0.1407    0.1349    0.1246    0.1155     0.105
                  -14    0.1123    0.1198    0.1156    0.1073   0.09982   0.09083
                  -12   0.09489     0.101   0.09756   0.09046   0.08356   0.07421
                  -10   0.07821   0.08166   0.07695   0.06788    0.0593   0.04929
                   -8   0.05618   0.05473   0.04911   0.04374   0.04002   0.03627
                   -6   0.03585   0.03828   0.04012   0.03966   0.03868   0.03694
                   -4   0.03389   0.03389   0.03389   0.03389   0.03389   0.03389
                   -2   0.02315   0.02315   0.02315   0.02315   0.02315   0.02315
                    0   0.01241   0.01241   0.01241   0.01241   0.01241   0.01241
                    2  0.001676  0.001676  0.001676  0.001676  0.001676  0.001676
                    4 -0.009063 -0.009063 -0.009063 -0.009063 -0.009063 -0.009063
                    6   -0.0198   -0.0198   -0.0198   -0.0198   -0.0198   -0.0198
                    8  -0.03054  -0.03054  -0.03054  -0.03054  -0.03054  -0.03054
                   10  -0.03639   -0.0392  -0.03921  -0.03825  -0.03726  -0.03612
                   12    -0.043  -0.04803  -0.04797  -0.04615  -0.04429  -0.04218
                   14  -0.04761  -0.05493   -0.0552  -0.05299  -0.05072  -0.04817
                   16  -0.05102  -0.05975  -0.05949  -0.05626  -0.05319  -0.04995
                   18   -0.0502   -0.0609  -0.06031  -0.05688  -0.05331  -0.04922
                   20  -0.07784  -0.06898  -0.06085  -0.05689  -0.05232  -0.04847
                   22   -0.1094   -0.1156   -0.1051  -0.08328  -0.07324  -0.06921
                   24    -0.136   -0.1438   -0.1384    -0.127   -0.1136   -0.0999
                   30   -0.1756   -0.1756   -0.1756   -0.1756   -0.1756   -0.1756
                   40   -0.2257   -0.2257   -0.2257   -0.2257   -0.2257   -0.2257
                   60   -0.3041   -0.3041   -0.3041   -0.3041   -0.3041   -0.3041
                   90   -0.3512   -0.3512   -0.3512   -0.3512   -0.3512   -0.3512
              </tableData>
            </table>
            <product>
              <property> aero/ci2vel </property>
              <property> velocities/q-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4     -1.66
                      0     -1.71
                      4    -1.752
                      8    -1.785
                     12    -1.809
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/de-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4   -0.4177
                      0   -0.4407
                      4   -0.4572
                      8    -0.467
                     12   -0.4699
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
                     -4   0.03624
                      0   0.02639
                      4   0.01641
                      8  0.006355
                     12 -0.003734
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/p-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4    0.1046
                      0   0.03265
                      4  -0.03944
                      8   -0.1114
                     12   -0.1827
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/bi2vel </property>
              <property> velocities/r-aero-rad_sec </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4  -0.02293
                      0  -0.02143
                      4  -0.01912
                      8  -0.01652
                     12 -0.009136
                </tableData>
              </table>
            </product>
            <product>
              <property> aero/da-rad </property>
              <table>
                <independentVar lookup="row"> aero/alpha-deg </independentVar>
                <tableData>
                     -4  -0.02713
                      0  -0.01237
                      4  0.002912
                      8   0.01842
                     12   0.03384
                </tableData>
              </table>
            </product>
          </sum>
        </product>
      </function>
    </axis>
</aerodynamics>
