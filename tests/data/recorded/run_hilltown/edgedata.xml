<?xml version="1.0" encoding="UTF-8"?>
<!-- sumo-roadload: energy_wh is the measured battery energy per edge traversal [Wh]; route with the duarouter options weight-files (this file) and weight-attribute routing_wh: the energy of vType 'ev_car' (measured, else the static model) reduced by a potential, never negative, on every normal and internal edge -->
<meandata>
    <interval begin="0.00" end="300.00" id="roadload">
        <edge id="n0_0ton0_1" routing_wh="19.722650452082974" energy_wh="19.755053" wh_per_km="120.3801" traversals="5" traveltime="13.160" sampledSeconds="65.80"/>
        <edge id="n0_0ton1_0" routing_wh="55.03279638055779" energy_wh="55.032796" wh_per_km="323.0246" traversals="8" traveltime="12.850" sampledSeconds="102.80"/>
        <edge id="n0_1ton0_0" routing_wh="0" energy_wh="-7.887130" wh_per_km="-47.3116" traversals="7" traveltime="12.857" sampledSeconds="90.00"/>
        <edge id="n0_1ton0_2" routing_wh="12.955005153598655" energy_wh="13.052214" wh_per_km="82.0885" traversals="4" traveltime="14.400" sampledSeconds="57.60"/>
        <edge id="n0_1ton1_1" routing_wh="25.51716412747533" energy_wh="25.970803" wh_per_km="190.9377" traversals="6" traveltime="13.200" sampledSeconds="79.20"/>
        <edge id="n0_2ton0_1" routing_wh="25.489617011381483" energy_wh="25.327603" wh_per_km="151.9648" traversals="7" traveltime="13.286" sampledSeconds="93.00"/>
        <edge id="n0_2ton0_3" routing_wh="34.92875138146686" energy_wh="35.090765" wh_per_km="325.9536" traversals="3" traveltime="8.200" sampledSeconds="24.60"/>
        <edge id="n0_2ton1_2" routing_wh="52.55396851493042" energy_wh="56.863542" wh_per_km="334.6099" traversals="6" traveltime="13.433" sampledSeconds="80.60"/>
        <edge id="n0_3ton0_2" routing_wh="18.470414090184516" energy_wh="18.373206" wh_per_km="108.5341" traversals="9" traveltime="14.200" sampledSeconds="127.80"/>
        <edge id="n0_3ton0_4" routing_wh="19.39262004855619" energy_wh="20.364704" wh_per_km="123.6610" traversals="4" traveltime="14.100" sampledSeconds="56.40"/>
        <edge id="n0_3ton1_3" routing_wh="14.564821538922313" energy_wh="25.030928" wh_per_km="145.4966" traversals="3" traveltime="16.000" sampledSeconds="48.00"/>
        <edge id="n0_4ton0_3" routing_wh="19.763619140295948" energy_wh="18.694327" wh_per_km="115.2008" traversals="7" traveltime="11.657" sampledSeconds="81.60"/>
        <edge id="n0_4ton0_5" routing_wh="2.008532189790533" energy_wh="1.166059" wh_per_km="7.3168" traversals="4" traveltime="12.550" sampledSeconds="50.20"/>
        <edge id="n0_4ton1_4" routing_wh="48.224621345802376" energy_wh="76.512271" wh_per_km="445.9446" traversals="7" traveltime="16.000" sampledSeconds="112.00"/>
        <edge id="n0_5ton0_4" routing_wh="36.608672486808814" energy_wh="37.548354" wh_per_km="221.5179" traversals="8" traveltime="13.550" sampledSeconds="108.40"/>
        <edge id="n0_5ton1_5" routing_wh="42.3968806341728" energy_wh="49.817123" wh_per_km="295.4489" traversals="9" traveltime="12.933" sampledSeconds="116.40"/>
        <edge id="n1_0ton0_0" routing_wh="0" energy_wh="-16.867093" wh_per_km="-102.2908" traversals="2" traveltime="13.100" sampledSeconds="26.20"/>
        <edge id="n1_0ton1_1" routing_wh="30.771656824909886" energy_wh="31.225296" wh_per_km="196.0170" traversals="5" traveltime="14.320" sampledSeconds="71.60"/>
        <edge id="n1_0ton2_0" routing_wh="18.65503474881706" energy_wh="18.719840" wh_per_km="119.3113" traversals="10" traveltime="12.020" sampledSeconds="120.20"/>
        <edge id="n1_1ton0_1" routing_wh="2.810324953127613" energy_wh="2.389088" wh_per_km="14.4086" traversals="2" traveltime="15.800" sampledSeconds="31.60"/>
        <edge id="n1_1ton1_0" routing_wh="16.69735832369528" energy_wh="16.211316" wh_per_km="100.4526" traversals="3" traveltime="16.200" sampledSeconds="48.60"/>
        <edge id="n1_1ton1_2" routing_wh="11.292503197333636" energy_wh="15.310451" wh_per_km="119.7856" traversals="5" traveltime="12.440" sampledSeconds="62.20"/>
        <edge id="n1_1ton2_1" routing_wh="13.745994133456993" energy_wh="15.949385" wh_per_km="95.9012" traversals="5" traveltime="19.880" sampledSeconds="99.40"/>
        <edge id="n1_1ton2_2" routing_wh="37.70499907045143" traversals="0" traveltime="19.347"/>
        <edge id="n1_2ton0_2" routing_wh="0.9075932654329614" energy_wh="-3.369577" wh_per_km="-20.2940" traversals="7" traveltime="13.114" sampledSeconds="91.80"/>
        <edge id="n1_2ton1_1" routing_wh="15.023804118140385" energy_wh="11.232676" wh_per_km="70.3616" traversals="3" traveltime="15.867" sampledSeconds="47.60"/>
        <edge id="n1_2ton1_3" routing_wh="31.744301244624957" energy_wh="37.933237" wh_per_km="335.8314" traversals="6" traveltime="11.100" sampledSeconds="66.60"/>
        <edge id="n1_2ton2_2" routing_wh="41.5263848902318" energy_wh="67.481033" wh_per_km="460.0563" traversals="14" traveltime="23.757" sampledSeconds="332.60"/>
        <edge id="n1_3ton0_3" routing_wh="1.6685415821739489" energy_wh="-8.603148" wh_per_km="-49.5659" traversals="5" traveltime="16.360" sampledSeconds="81.80"/>
        <edge id="n1_3ton1_2" routing_wh="14.90233246677663" energy_wh="9.555869" wh_per_km="54.7402" traversals="10" traveltime="18.680" sampledSeconds="186.80"/>
        <edge id="n1_3ton1_4" routing_wh="12.692949085050783" energy_wh="31.616188" wh_per_km="204.5526" traversals="3" traveltime="15.600" sampledSeconds="46.80"/>
        <edge id="n1_3ton2_3" routing_wh="41.309501792641306" energy_wh="79.544813" wh_per_km="489.1252" traversals="5" traveltime="16.440" sampledSeconds="82.20"/>
        <edge id="n1_4ton0_4" routing_wh="7.391775623224178" energy_wh="-20.474638" wh_per_km="-122.9278" traversals="4" traveltime="14.550" sampledSeconds="58.20"/>
        <edge id="n1_4ton1_3" routing_wh="16.258779938967102" energy_wh="-2.437639" wh_per_km="-15.3310" traversals="8" traveltime="16.875" sampledSeconds="135.00"/>
        <edge id="n1_4ton1_5" routing_wh="14.40704974464083" energy_wh="-6.946399" wh_per_km="-41.7238" traversals="5" traveltime="16.360" sampledSeconds="81.80"/>
        <edge id="n1_4ton2_4" routing_wh="15.488235171805153" energy_wh="7.322728" wh_per_km="46.9426" traversals="9" traveltime="14.844" sampledSeconds="133.60"/>
        <edge id="n1_5ton0_5" routing_wh="1.77831151728844" energy_wh="-5.998362" wh_per_km="-36.6153" traversals="6" traveltime="12.533" sampledSeconds="75.20"/>
        <edge id="n1_5ton1_4" routing_wh="43.21553716450109" energy_wh="64.925417" wh_per_km="392.0695" traversals="7" traveltime="17.771" sampledSeconds="124.40"/>
        <edge id="n1_5ton2_5" routing_wh="12.412995860662498" energy_wh="7.455367" wh_per_km="45.0908" traversals="16" traveltime="12.475" sampledSeconds="199.60"/>
        <edge id="n2_0ton1_0" routing_wh="5.423589073332625" energy_wh="5.358783" wh_per_km="39.9472" traversals="5" traveltime="9.680" sampledSeconds="48.40"/>
        <edge id="n2_0ton2_1" routing_wh="26.811924172363167" energy_wh="29.177329" wh_per_km="241.1615" traversals="8" traveltime="12.075" sampledSeconds="96.60"/>
        <edge id="n2_0ton3_0" routing_wh="22.164491139984072" energy_wh="22.196894" wh_per_km="132.7022" traversals="7" traveltime="12.571" sampledSeconds="88.00"/>
        <edge id="n2_1ton1_1" routing_wh="19.85231274971325" energy_wh="18.037756" wh_per_km="109.1280" traversals="4" traveltime="15.600" sampledSeconds="62.40"/>
        <edge id="n2_1ton2_0" routing_wh="4.128593711148277" energy_wh="1.568772" wh_per_km="12.1799" traversals="5" traveltime="12.400" sampledSeconds="62.00"/>
        <edge id="n2_1ton2_2" routing_wh="34.635564702716536" energy_wh="62.599186" wh_per_km="340.4390" traversals="8" traveltime="43.950" sampledSeconds="351.60"/>
        <edge id="n2_1ton3_1" routing_wh="28.699011086711817" energy_wh="30.805193" wh_per_km="212.7999" traversals="9" traveltime="15.133" sampledSeconds="136.20"/>
        <edge id="n2_2ton1_1" routing_wh="10.749243620408185" traversals="0" traveltime="19.347"/>
        <edge id="n2_2ton1_2" routing_wh="6.11010168503634" energy_wh="-19.358504" wh_per_km="-136.6555" traversals="13" traveltime="11.723" sampledSeconds="152.40"/>
        <edge id="n2_2ton2_1" routing_wh="10.141461788564913" energy_wh="-17.076895" wh_per_km="-99.8220" traversals="12" traveltime="16.500" sampledSeconds="198.00"/>
        <edge id="n2_2ton2_3" routing_wh="32.373451125558205" energy_wh="50.843051" wh_per_km="299.6118" traversals="7" traveltime="16.571" sampledSeconds="116.00"/>
        <edge id="n2_2ton3_2" routing_wh="33.39516462525451" energy_wh="38.514808" wh_per_km="230.4959" traversals="11" traveltime="12.982" sampledSeconds="142.80"/>
        <edge id="n2_2ton3_3" routing_wh="37.99409247354844" traversals="0" traveltime="19.446"/>
        <edge id="n2_3ton1_3" routing_wh="7.588059036892321" energy_wh="-30.517641" wh_per_km="-182.6926" traversals="5" traveltime="15.360" sampledSeconds="76.80"/>
        <edge id="n2_3ton2_2" routing_wh="13.14462913575081" energy_wh="-5.324970" wh_per_km="-31.3924" traversals="7" traveltime="44.486" sampledSeconds="311.40"/>
        <edge id="n2_3ton2_4" routing_wh="19.318385537967046" energy_wh="-8.710042" wh_per_km="-63.1589" traversals="5" traveltime="12.240" sampledSeconds="61.20"/>
        <edge id="n2_3ton3_3" routing_wh="35.02829965234849" energy_wh="36.454023" wh_per_km="210.8260" traversals="6" traveltime="17.100" sampledSeconds="102.60"/>
        <edge id="n2_4ton1_4" routing_wh="12.403481543680597" energy_wh="21.573476" wh_per_km="141.3009" traversals="4" traveltime="14.250" sampledSeconds="57.00"/>
        <edge id="n2_4ton2_3" routing_wh="45.526082718596975" energy_wh="74.008149" wh_per_km="485.9365" traversals="7" traveltime="14.200" sampledSeconds="99.40"/>
        <edge id="n2_4ton2_5" routing_wh="7.847163171746658" energy_wh="-9.488338" wh_per_km="-55.6016" traversals="2" traveltime="17.900" sampledSeconds="35.80"/>
        <edge id="n2_4ton3_4" routing_wh="17.625921906576714" energy_wh="9.654832" wh_per_km="52.2565" traversals="10" traveltime="18.300" sampledSeconds="183.00"/>
        <edge id="n2_5ton1_5" routing_wh="5.046703097553448" energy_wh="11.106028" wh_per_km="74.0776" traversals="9" traveltime="12.800" sampledSeconds="115.20"/>
        <edge id="n2_5ton2_4" routing_wh="48.13608022344508" energy_wh="66.605680" wh_per_km="386.0170" traversals="5" traveltime="16.240" sampledSeconds="81.20"/>
        <edge id="n2_5ton3_5" routing_wh="9.868337923735465" energy_wh="7.762156" wh_per_km="46.6382" traversals="17" traveltime="12.859" sampledSeconds="218.60"/>
        <edge id="n3_0ton2_0" routing_wh="6.79422846773304" energy_wh="6.761826" wh_per_km="42.5709" traversals="8" traveltime="12.025" sampledSeconds="96.20"/>
        <edge id="n3_0ton3_1" routing_wh="34.72790766276491" energy_wh="38.616244" wh_per_km="253.9122" traversals="7" traveltime="13.400" sampledSeconds="93.80"/>
        <edge id="n3_0ton4_0" routing_wh="12.48538874098904" energy_wh="13.360265" wh_per_km="79.4554" traversals="7" traveltime="14.343" sampledSeconds="100.40"/>
        <edge id="n3_1ton2_1" routing_wh="21.38559836765321" energy_wh="20.316306" wh_per_km="123.4713" traversals="2" traveltime="15.500" sampledSeconds="31.00"/>
        <edge id="n3_1ton3_0" routing_wh="3.5069510161409876" energy_wh="-0.770219" wh_per_km="-5.4221" traversals="4" traveltime="14.550" sampledSeconds="58.20"/>
        <edge id="n3_1ton3_2" routing_wh="45.510594251911144" energy_wh="77.038525" wh_per_km="448.5260" traversals="8" traveltime="16.875" sampledSeconds="135.00"/>
        <edge id="n3_1ton4_1" routing_wh="14.203030083235245" energy_wh="24.085886" wh_per_km="163.1643" traversals="6" traveltime="16.367" sampledSeconds="98.20"/>
        <edge id="n3_2ton2_2" routing_wh="31.383542395662232" energy_wh="26.263899" wh_per_km="145.3849" traversals="21" traveltime="46.600" sampledSeconds="978.60"/>
        <edge id="n3_2ton3_1" routing_wh="6.619318149653093" energy_wh="-23.774514" wh_per_km="-137.7852" traversals="2" traveltime="18.200" sampledSeconds="36.40"/>
        <edge id="n3_2ton3_3" routing_wh="34.139331771250355" energy_wh="48.915011" wh_per_km="344.7726" traversals="6" traveltime="12.833" sampledSeconds="77.00"/>
        <edge id="n3_2ton4_2" routing_wh="14.45916854540091" energy_wh="-4.852904" wh_per_km="-26.9206" traversals="11" traveltime="37.127" sampledSeconds="408.40"/>
        <edge id="n3_3ton2_2" routing_wh="21.807844219607627" traversals="0" traveltime="19.446"/>
        <edge id="n3_3ton2_3" routing_wh="18.60208538837628" energy_wh="17.176362" wh_per_km="104.4813" traversals="5" traveltime="15.080" sampledSeconds="75.40"/>
        <edge id="n3_3ton3_2" routing_wh="11.049933639166529" energy_wh="-3.725746" wh_per_km="-27.3937" traversals="10" traveltime="18.540" sampledSeconds="185.40"/>
        <edge id="n3_3ton3_4" routing_wh="10.278882463319068" energy_wh="-27.697206" wh_per_km="-182.4873" traversals="6" traveltime="13.800" sampledSeconds="82.80"/>
        <edge id="n3_3ton4_3" routing_wh="0" energy_wh="-44.240360" wh_per_km="-279.4439" traversals="5" traveltime="21.200" sampledSeconds="106.00"/>
        <edge id="n3_3ton4_4" routing_wh="10.00808140896534" traversals="0" traveltime="19.158"/>
        <edge id="n3_4ton2_4" routing_wh="17.016635844750986" energy_wh="25.538574" wh_per_km="143.1022" traversals="5" traveltime="16.840" sampledSeconds="84.20"/>
        <edge id="n3_4ton3_3" routing_wh="39.49148586740049" energy_wh="77.921214" wh_per_km="458.3534" traversals="12" traveltime="16.250" sampledSeconds="195.00"/>
        <edge id="n3_4ton3_5" routing_wh="11.685762713946453" energy_wh="0.733614" wh_per_km="5.5154" traversals="6" traveltime="12.967" sampledSeconds="77.80"/>
        <edge id="n3_4ton4_4" routing_wh="10.329275965523136" energy_wh="1.224087" wh_per_km="9.1040" traversals="12" traveltime="39.683" sampledSeconds="476.20"/>
        <edge id="n3_5ton2_5" routing_wh="13.103449810973876" energy_wh="14.755993" wh_per_km="86.6310" traversals="4" traveltime="10.800" sampledSeconds="43.20"/>
        <edge id="n3_5ton3_4" routing_wh="39.2327094179219" energy_wh="50.832914" wh_per_km="317.1216" traversals="5" traveltime="15.640" sampledSeconds="78.20"/>
        <edge id="n3_5ton4_5" routing_wh="2.467642472185283" energy_wh="1.851989" wh_per_km="11.4533" traversals="14" traveltime="13.043" sampledSeconds="182.60"/>
        <edge id="n4_0ton3_0" routing_wh="33.705510568633436" energy_wh="32.539010" wh_per_km="227.9125" traversals="12" traveltime="10.867" sampledSeconds="130.40"/>
        <edge id="n4_0ton4_1" routing_wh="53.51788619801313" energy_wh="66.414203" wh_per_km="436.6722" traversals="10" traveltime="20.320" sampledSeconds="203.20"/>
        <edge id="n4_0ton5_0" routing_wh="25.63564781203577" energy_wh="26.834552" wh_per_km="186.4883" traversals="7" traveltime="12.400" sampledSeconds="86.80"/>
        <edge id="n4_1ton3_1" routing_wh="24.74042322814615" energy_wh="15.278804" wh_per_km="94.4649" traversals="6" traveltime="15.200" sampledSeconds="91.20"/>
        <edge id="n4_1ton4_0" routing_wh="0.864675588302016" energy_wh="-11.675210" wh_per_km="-76.4181" traversals="10" traveltime="14.020" sampledSeconds="140.20"/>
        <edge id="n4_1ton4_2" routing_wh="34.676005918226785" energy_wh="37.430244" wh_per_km="198.4422" traversals="12" traveltime="31.017" sampledSeconds="372.20"/>
        <edge id="n4_1ton5_1" routing_wh="22.071054662958794" energy_wh="41.836766" wh_per_km="241.8159" traversals="4" traveltime="17.250" sampledSeconds="69.00"/>
        <edge id="n4_2ton3_2" routing_wh="50.397666732536855" energy_wh="69.288503" wh_per_km="414.0547" traversals="18" traveltime="12.800" sampledSeconds="230.40"/>
        <edge id="n4_2ton4_1" routing_wh="26.40453671752387" energy_wh="24.071535" wh_per_km="132.2001" traversals="13" traveltime="30.615" sampledSeconds="398.00"/>
        <edge id="n4_2ton4_3" routing_wh="29.263006697208368" energy_wh="22.166792" wh_per_km="131.7385" traversals="15" traveltime="26.547" sampledSeconds="398.20"/>
        <edge id="n4_2ton5_2" routing_wh="24.079850208795076" energy_wh="27.417339" wh_per_km="172.5987" traversals="14" traveltime="12.586" sampledSeconds="176.20"/>
        <edge id="n4_3ton3_3" routing_wh="48.76850399274442" energy_wh="90.341304" wh_per_km="563.8416" traversals="6" traveltime="16.433" sampledSeconds="98.60"/>
        <edge id="n4_3ton4_2" routing_wh="23.233394340542244" energy_wh="31.139679" wh_per_km="194.8991" traversals="23" traveltime="27.974" sampledSeconds="643.40"/>
        <edge id="n4_3ton4_4" routing_wh="20.49187540440147" energy_wh="14.821384" wh_per_km="92.5744" traversals="17" traveltime="36.965" sampledSeconds="628.40"/>
        <edge id="n4_3ton5_3" routing_wh="27.934276215237556" energy_wh="20.254811" wh_per_km="130.4099" traversals="3" traveltime="15.600" sampledSeconds="46.80"/>
        <edge id="n4_4ton3_3" routing_wh="50.06340348403474" traversals="0" traveltime="19.158"/>
        <edge id="n4_4ton3_4" routing_wh="18.40492695406235" energy_wh="27.898949" wh_per_km="212.3473" traversals="14" traveltime="12.914" sampledSeconds="180.80"/>
        <edge id="n4_4ton4_3" routing_wh="32.95834206322963" energy_wh="39.309292" wh_per_km="259.0685" traversals="21" traveltime="28.019" sampledSeconds="588.40"/>
        <edge id="n4_4ton4_5" routing_wh="16.049876664429082" energy_wh="13.846486" wh_per_km="85.9219" traversals="6" traveltime="13.567" sampledSeconds="81.40"/>
        <edge id="n4_4ton5_4" routing_wh="12.989494990123887" energy_wh="10.656493" wh_per_km="75.4750" traversals="12" traveltime="13.400" sampledSeconds="160.80"/>
        <edge id="n4_5ton3_5" routing_wh="36.32482084542589" energy_wh="36.908071" wh_per_km="229.4702" traversals="5" traveltime="10.560" sampledSeconds="52.80"/>
        <edge id="n4_5ton4_4" routing_wh="53.493994995857626" energy_wh="55.859400" wh_per_km="326.3835" traversals="17" traveltime="28.529" sampledSeconds="485.00"/>
        <edge id="n4_5ton5_5" routing_wh="36.693884232039466" energy_wh="36.531870" wh_per_km="243.7282" traversals="5" traveltime="12.480" sampledSeconds="62.40"/>
        <edge id="n5_0ton4_0" routing_wh="29.089412789190423" energy_wh="28.344148" wh_per_km="178.4852" traversals="11" traveltime="12.800" sampledSeconds="140.80"/>
        <edge id="n5_0ton5_1" routing_wh="48.40521752700176" energy_wh="80.030356" wh_per_km="459.1158" traversals="4" traveltime="15.050" sampledSeconds="60.20"/>
        <edge id="n5_0ton6_0" routing_wh="5.796650486105325" energy_wh="3.787677" wh_per_km="23.2454" traversals="8" traveltime="12.725" sampledSeconds="101.80"/>
        <edge id="n5_1ton4_1" routing_wh="25.790817975478962" energy_wh="6.025106" wh_per_km="34.0096" traversals="3" traveltime="25.933" sampledSeconds="77.80"/>
        <edge id="n5_1ton5_0" routing_wh="5.32341892655717" energy_wh="-25.750872" wh_per_km="-151.6592" traversals="7" traveltime="16.800" sampledSeconds="117.60"/>
        <edge id="n5_1ton5_2" routing_wh="20.523820919680883" energy_wh="6.428600" wh_per_km="39.7341" traversals="7" traveltime="14.971" sampledSeconds="104.80"/>
        <edge id="n5_1ton6_1" routing_wh="3.981039272364372" energy_wh="-26.574807" wh_per_km="-167.0183" traversals="4" traveltime="14.650" sampledSeconds="58.60"/>
        <edge id="n5_2ton4_2" routing_wh="29.7022230918248" energy_wh="27.401624" wh_per_km="167.3873" traversals="17" traveltime="30.424" sampledSeconds="517.20"/>
        <edge id="n5_2ton5_1" routing_wh="30.61599526545154" energy_wh="44.711216" wh_per_km="292.7439" traversals="7" traveltime="14.600" sampledSeconds="102.20"/>
        <edge id="n5_2ton5_3" routing_wh="17.68850492177015" energy_wh="-0.748692" wh_per_km="-4.7305" traversals="4" traveltime="13.850" sampledSeconds="55.40"/>
        <edge id="n5_2ton6_2" routing_wh="0" energy_wh="-29.960705" wh_per_km="-183.0186" traversals="12" traveltime="13.250" sampledSeconds="159.00"/>
        <edge id="n5_3ton4_3" routing_wh="23.655844775290632" energy_wh="31.724143" wh_per_km="211.2413" traversals="10" traveltime="26.440" sampledSeconds="264.40"/>
        <edge id="n5_3ton5_2" routing_wh="15.117323734426137" energy_wh="33.813743" wh_per_km="218.2521" traversals="6" traveltime="14.733" sampledSeconds="88.40"/>
        <edge id="n5_3ton5_4" routing_wh="8.870367852431658" energy_wh="8.125103" wh_per_km="56.9000" traversals="5" traveltime="20.680" sampledSeconds="103.40"/>
        <edge id="n5_3ton6_3" routing_wh="1.695547014826204" energy_wh="0.885477" wh_per_km="5.5327" traversals="2" traveltime="17.900" sampledSeconds="35.80"/>
        <edge id="n5_4ton4_4" routing_wh="27.395850641713178" energy_wh="29.631644" wh_per_km="187.3990" traversals="14" traveltime="42.943" sampledSeconds="601.20"/>
        <edge id="n5_4ton5_3" routing_wh="11.611073358085807" energy_wh="12.323935" wh_per_km="84.2661" traversals="8" traveltime="13.475" sampledSeconds="107.80"/>
        <edge id="n5_4ton5_5" routing_wh="16.863442027785037" energy_wh="16.733831" wh_per_km="100.9727" traversals="5" traveltime="15.520" sampledSeconds="77.60"/>
        <edge id="n5_4ton6_4" routing_wh="5.591013366651225" energy_wh="5.461402" wh_per_km="30.8685" traversals="6" traveltime="17.133" sampledSeconds="102.80"/>
        <edge id="n5_5ton4_5" routing_wh="20.44206105810177" energy_wh="20.571672" wh_per_km="124.7476" traversals="6" traveltime="12.433" sampledSeconds="74.60"/>
        <edge id="n5_5ton5_4" routing_wh="11.281687850669691" energy_wh="11.411299" wh_per_km="86.1757" traversals="4" traveltime="13.050" sampledSeconds="52.20"/>
        <edge id="n5_5ton6_5" routing_wh="30.97348320272916" energy_wh="30.973483" wh_per_km="283.0328" traversals="3" traveltime="8.333" sampledSeconds="25.00"/>
        <edge id="n6_0ton5_0" routing_wh="46.06913828706178" energy_wh="47.883695" wh_per_km="283.5894" traversals="5" traveltime="13.200" sampledSeconds="66.00"/>
        <edge id="n6_0ton6_1" routing_wh="53.381619966938345" energy_wh="55.617414" wh_per_km="323.6087" traversals="6" traveltime="13.167" sampledSeconds="79.00"/>
        <edge id="n6_1ton5_1" routing_wh="40.282929742940404" energy_wh="71.519235" wh_per_km="453.5121" traversals="3" traveltime="15.000" sampledSeconds="45.00"/>
        <edge id="n6_1ton6_0" routing_wh="0" energy_wh="-25.085493" wh_per_km="-156.8319" traversals="3" traveltime="11.800" sampledSeconds="35.40"/>
        <edge id="n6_1ton6_2" routing_wh="16.383956694874517" energy_wh="15.768303" wh_per_km="92.6762" traversals="7" traveltime="13.343" sampledSeconds="93.40"/>
        <edge id="n6_2ton5_2" routing_wh="58.07011837463099" energy_wh="76.215690" wh_per_km="505.8958" traversals="9" traveltime="11.644" sampledSeconds="104.80"/>
        <edge id="n6_2ton6_1" routing_wh="38.16923446569433" energy_wh="39.432944" wh_per_km="253.5872" traversals="6" traveltime="12.600" sampledSeconds="75.60"/>
        <edge id="n6_2ton6_3" routing_wh="33.720268844299106" energy_wh="31.970517" wh_per_km="197.0211" traversals="9" traveltime="13.311" sampledSeconds="119.80"/>
        <edge id="n6_3ton5_3" routing_wh="34.2411760560665" energy_wh="35.083649" wh_per_km="222.8733" traversals="6" traveltime="17.067" sampledSeconds="102.40"/>
        <edge id="n6_3ton6_2" routing_wh="8.416156140676291" energy_wh="9.777074" wh_per_km="69.7125" traversals="6" traveltime="12.133" sampledSeconds="72.80"/>
        <edge id="n6_3ton6_4" routing_wh="7.194067855890281" energy_wh="7.161665" wh_per_km="43.1246" traversals="6" traveltime="14.567" sampledSeconds="87.40"/>
        <edge id="n6_4ton5_4" routing_wh="24.46033341986502" energy_wh="24.589945" wh_per_km="136.0290" traversals="8" traveltime="17.250" sampledSeconds="138.00"/>
        <edge id="n6_4ton6_3" routing_wh="23.601674102705708" energy_wh="23.634077" wh_per_km="142.5140" traversals="6" traveltime="12.833" sampledSeconds="77.00"/>
        <edge id="n6_4ton6_5" routing_wh="5.202574129163152" energy_wh="5.202574" wh_per_km="31.5762" traversals="6" traveltime="12.233" sampledSeconds="73.40"/>
        <edge id="n6_5ton5_5" routing_wh="57.29982702322593" energy_wh="57.299827" wh_per_km="387.8231" traversals="6" traveltime="10.733" sampledSeconds="64.40"/>
        <edge id="n6_5ton6_4" routing_wh="15.96438420292517" energy_wh="15.964384" wh_per_km="95.8511" traversals="5" traveltime="12.320" sampledSeconds="61.60"/>
        <edge id=":n0_0_0" routing_wh="0"/>
        <edge id=":n0_0_1" routing_wh="0"/>
        <edge id=":n0_1_0" routing_wh="0"/>
        <edge id=":n0_1_1" routing_wh="0"/>
        <edge id=":n0_1_2" routing_wh="0"/>
        <edge id=":n0_1_3" routing_wh="0"/>
        <edge id=":n0_1_4" routing_wh="0"/>
        <edge id=":n0_1_5" routing_wh="0"/>
        <edge id=":n0_1_6" routing_wh="0"/>
        <edge id=":n0_2_0" routing_wh="0"/>
        <edge id=":n0_2_1" routing_wh="0.06480561208332397"/>
        <edge id=":n0_2_2" routing_wh="0.06480561208332397"/>
        <edge id=":n0_2_3" routing_wh="0"/>
        <edge id=":n0_2_4" routing_wh="0"/>
        <edge id=":n0_2_5" routing_wh="0"/>
        <edge id=":n0_3_0" routing_wh="0"/>
        <edge id=":n0_3_1" routing_wh="0"/>
        <edge id=":n0_3_2" routing_wh="0.06480561208332397"/>
        <edge id=":n0_3_3" routing_wh="0.06480561208332397"/>
        <edge id=":n0_3_4" routing_wh="0"/>
        <edge id=":n0_3_5" routing_wh="0"/>
        <edge id=":n0_3_6" routing_wh="0"/>
        <edge id=":n0_4_0" routing_wh="0"/>
        <edge id=":n0_4_1" routing_wh="0.09720841812500212"/>
        <edge id=":n0_4_2" routing_wh="0.4212364785416541"/>
        <edge id=":n0_4_3" routing_wh="0.3240280604166522"/>
        <edge id=":n0_4_4" routing_wh="0"/>
        <edge id=":n0_4_5" routing_wh="0"/>
        <edge id=":n0_4_6" routing_wh="0"/>
        <edge id=":n0_5_0" routing_wh="0"/>
        <edge id=":n0_5_1" routing_wh="0"/>
        <edge id=":n1_0_0" routing_wh="0"/>
        <edge id=":n1_0_1" routing_wh="0"/>
        <edge id=":n1_0_2" routing_wh="0"/>
        <edge id=":n1_0_3" routing_wh="0"/>
        <edge id=":n1_0_4" routing_wh="0"/>
        <edge id=":n1_0_5" routing_wh="0"/>
        <edge id=":n1_0_6" routing_wh="0"/>
        <edge id=":n1_1_0" routing_wh="0.19441683625000425"/>
        <edge id=":n1_1_1" routing_wh="0.1620140302083261"/>
        <edge id=":n1_1_10" routing_wh="0.1620140302083261"/>
        <edge id=":n1_1_11" routing_wh="0.12961122416664794"/>
        <edge id=":n1_1_12" routing_wh="0"/>
        <edge id=":n1_1_13" routing_wh="0"/>
        <edge id=":n1_1_14" routing_wh="0"/>
        <edge id=":n1_1_15" routing_wh="0"/>
        <edge id=":n1_1_16" routing_wh="0"/>
        <edge id=":n1_1_17" routing_wh="0.03240280604167815"/>
        <edge id=":n1_1_18" routing_wh="0.03240280604167815"/>
        <edge id=":n1_1_19" routing_wh="0.03240280604167815"/>
        <edge id=":n1_1_2" routing_wh="0.19441683625000425"/>
        <edge id=":n1_1_20" routing_wh="0"/>
        <edge id=":n1_1_21" routing_wh="0"/>
        <edge id=":n1_1_22" routing_wh="0"/>
        <edge id=":n1_1_3" routing_wh="0.19441683625000425"/>
        <edge id=":n1_1_4" routing_wh="5.2671678068916545"/>
        <edge id=":n1_1_5" routing_wh="5.696959730637522"/>
        <edge id=":n1_1_6" routing_wh="5.8391768579089955"/>
        <edge id=":n1_1_7" routing_wh="5.895860550166091"/>
        <edge id=":n1_1_8" routing_wh="0.1620140302083261"/>
        <edge id=":n1_1_9" routing_wh="0.1620140302083261"/>
        <edge id=":n1_2_0" routing_wh="0.9396813752083755"/>
        <edge id=":n1_2_1" routing_wh="0.972084181249989"/>
        <edge id=":n1_2_10" routing_wh="0"/>
        <edge id=":n1_2_11" routing_wh="0"/>
        <edge id=":n1_2_13" routing_wh="0"/>
        <edge id=":n1_2_14" routing_wh="0"/>
        <edge id=":n1_2_15" routing_wh="0"/>
        <edge id=":n1_2_2" routing_wh="0.972084181249989"/>
        <edge id=":n1_2_3" routing_wh="0.48604209062494597"/>
        <edge id=":n1_2_4" routing_wh="0.45363928458333247"/>
        <edge id=":n1_2_6" routing_wh="0.48604209062494597"/>
        <edge id=":n1_2_7" routing_wh="0.03240280604161348"/>
        <edge id=":n1_2_8" routing_wh="0.03240280604161348"/>
        <edge id=":n1_2_9" routing_wh="0"/>
        <edge id=":n1_3_0" routing_wh="0.12961122416664794"/>
        <edge id=":n1_3_1" routing_wh="0.12961122416664794"/>
        <edge id=":n1_3_10" routing_wh="0.09720841812500212"/>
        <edge id=":n1_3_11" routing_wh="0.22681964229165008"/>
        <edge id=":n1_3_12" routing_wh="0"/>
        <edge id=":n1_3_13" routing_wh="0"/>
        <edge id=":n1_3_2" routing_wh="0"/>
        <edge id=":n1_3_3" routing_wh="0"/>
        <edge id=":n1_3_4" routing_wh="0"/>
        <edge id=":n1_3_5" routing_wh="0"/>
        <edge id=":n1_3_6" routing_wh="0"/>
        <edge id=":n1_3_7" routing_wh="0.12961122416664794"/>
        <edge id=":n1_3_8" routing_wh="0.12961122416664794"/>
        <edge id=":n1_3_9" routing_wh="0.22681964229165008"/>
        <edge id=":n1_4_0" routing_wh="0"/>
        <edge id=":n1_4_1" routing_wh="0"/>
        <edge id=":n1_4_10" routing_wh="0"/>
        <edge id=":n1_4_11" routing_wh="0"/>
        <edge id=":n1_4_12" routing_wh="0"/>
        <edge id=":n1_4_13" routing_wh="0"/>
        <edge id=":n1_4_2" routing_wh="0"/>
        <edge id=":n1_4_3" routing_wh="0"/>
        <edge id=":n1_4_4" routing_wh="0"/>
        <edge id=":n1_4_5" routing_wh="0"/>
        <edge id=":n1_4_6" routing_wh="0"/>
        <edge id=":n1_4_7" routing_wh="0"/>
        <edge id=":n1_4_8" routing_wh="0"/>
        <edge id=":n1_4_9" routing_wh="0"/>
        <edge id=":n1_5_0" routing_wh="0.22681964229165008"/>
        <edge id=":n1_5_1" routing_wh="0.5832505087499804"/>
        <edge id=":n1_5_2" routing_wh="0.35643086645833033"/>
        <edge id=":n1_5_3" routing_wh="0"/>
        <edge id=":n1_5_4" routing_wh="0"/>
        <edge id=":n1_5_5" routing_wh="0"/>
        <edge id=":n1_5_6" routing_wh="0"/>
        <edge id=":n2_0_0" routing_wh="0"/>
        <edge id=":n2_0_1" routing_wh="0"/>
        <edge id=":n2_0_2" routing_wh="0"/>
        <edge id=":n2_0_3" routing_wh="0"/>
        <edge id=":n2_0_4" routing_wh="0.03240280604167815"/>
        <edge id=":n2_0_5" routing_wh="0.03240280604167815"/>
        <edge id=":n2_0_6" routing_wh="0"/>
        <edge id=":n2_1_0" routing_wh="0.48604209062501064"/>
        <edge id=":n2_1_1" routing_wh="0.48604209062501064"/>
        <edge id=":n2_1_10" routing_wh="0.5184448966666888"/>
        <edge id=":n2_1_11" routing_wh="0.7452645389583389"/>
        <edge id=":n2_1_12" routing_wh="0"/>
        <edge id=":n2_1_13" routing_wh="0"/>
        <edge id=":n2_1_2" routing_wh="0.25922244833336056"/>
        <edge id=":n2_1_3" routing_wh="0"/>
        <edge id=":n2_1_4" routing_wh="0"/>
        <edge id=":n2_1_5" routing_wh="0"/>
        <edge id=":n2_1_6" routing_wh="0"/>
        <edge id=":n2_1_7" routing_wh="0.22681964229165008"/>
        <edge id=":n2_1_8" routing_wh="0.22681964229165008"/>
        <edge id=":n2_1_9" routing_wh="0.7452645389583389"/>
        <edge id=":n2_2_0" routing_wh="0"/>
        <edge id=":n2_2_1" routing_wh="0"/>
        <edge id=":n2_2_10" routing_wh="0"/>
        <edge id=":n2_2_11" routing_wh="0"/>
        <edge id=":n2_2_12" routing_wh="0"/>
        <edge id=":n2_2_14" routing_wh="0"/>
        <edge id=":n2_2_15" routing_wh="0"/>
        <edge id=":n2_2_16" routing_wh="0"/>
        <edge id=":n2_2_17" routing_wh="0"/>
        <edge id=":n2_2_18" routing_wh="0"/>
        <edge id=":n2_2_19" routing_wh="0"/>
        <edge id=":n2_2_2" routing_wh="0"/>
        <edge id=":n2_2_20" routing_wh="0"/>
        <edge id=":n2_2_21" routing_wh="8.597122622594693"/>
        <edge id=":n2_2_22" routing_wh="10.191574822273049"/>
        <edge id=":n2_2_23" routing_wh="10.454945314619334"/>
        <edge id=":n2_2_24" routing_wh="9.974838157914927"/>
        <edge id=":n2_2_25" routing_wh="9.166484621093861"/>
        <edge id=":n2_2_26" routing_wh="0"/>
        <edge id=":n2_2_27" routing_wh="0"/>
        <edge id=":n2_2_28" routing_wh="0"/>
        <edge id=":n2_2_3" routing_wh="0"/>
        <edge id=":n2_2_30" routing_wh="0"/>
        <edge id=":n2_2_31" routing_wh="0"/>
        <edge id=":n2_2_32" routing_wh="0"/>
        <edge id=":n2_2_33" routing_wh="0"/>
        <edge id=":n2_2_34" routing_wh="0"/>
        <edge id=":n2_2_35" routing_wh="0"/>
        <edge id=":n2_2_36" routing_wh="0"/>
        <edge id=":n2_2_37" routing_wh="0"/>
        <edge id=":n2_2_38" routing_wh="0"/>
        <edge id=":n2_2_39" routing_wh="0"/>
        <edge id=":n2_2_4" routing_wh="0"/>
        <edge id=":n2_2_40" routing_wh="0"/>
        <edge id=":n2_2_41" routing_wh="0"/>
        <edge id=":n2_2_42" routing_wh="0"/>
        <edge id=":n2_2_43" routing_wh="0"/>
        <edge id=":n2_2_5" routing_wh="8.65003024454923"/>
        <edge id=":n2_2_6" routing_wh="10.3071144439878"/>
        <edge id=":n2_2_7" routing_wh="10.490034795004508"/>
        <edge id=":n2_2_8" routing_wh="10.023166313567392"/>
        <edge id=":n2_2_9" routing_wh="9.164437755523048"/>
        <edge id=":n2_3_0" routing_wh="0"/>
        <edge id=":n2_3_1" routing_wh="0"/>
        <edge id=":n2_3_10" routing_wh="0"/>
        <edge id=":n2_3_11" routing_wh="0"/>
        <edge id=":n2_3_12" routing_wh="0"/>
        <edge id=":n2_3_13" routing_wh="0"/>
        <edge id=":n2_3_2" routing_wh="0"/>
        <edge id=":n2_3_3" routing_wh="0"/>
        <edge id=":n2_3_4" routing_wh="0"/>
        <edge id=":n2_3_5" routing_wh="0"/>
        <edge id=":n2_3_6" routing_wh="0"/>
        <edge id=":n2_3_7" routing_wh="0"/>
        <edge id=":n2_3_8" routing_wh="0"/>
        <edge id=":n2_3_9" routing_wh="0"/>
        <edge id=":n2_4_0" routing_wh="0.45363928458333247"/>
        <edge id=":n2_4_1" routing_wh="0.45363928458333247"/>
        <edge id=":n2_4_10" routing_wh="0.5508477027083023"/>
        <edge id=":n2_4_11" routing_wh="1.0044869872916347"/>
        <edge id=":n2_4_12" routing_wh="0"/>
        <edge id=":n2_4_13" routing_wh="0"/>
        <edge id=":n2_4_2" routing_wh="0"/>
        <edge id=":n2_4_3" routing_wh="0"/>
        <edge id=":n2_4_4" routing_wh="0"/>
        <edge id=":n2_4_5" routing_wh="0"/>
        <edge id=":n2_4_6" routing_wh="0"/>
        <edge id=":n2_4_7" routing_wh="0.45363928458333247"/>
        <edge id=":n2_4_8" routing_wh="0.45363928458333247"/>
        <edge id=":n2_4_9" routing_wh="1.0044869872916347"/>
        <edge id=":n2_5_0" routing_wh="0"/>
        <edge id=":n2_5_1" routing_wh="0"/>
        <edge id=":n2_5_2" routing_wh="0.1620140302083261"/>
        <edge id=":n2_5_3" routing_wh="0.6804589268749826"/>
        <edge id=":n2_5_4" routing_wh="0.5184448966666565"/>
        <edge id=":n2_5_5" routing_wh="0"/>
        <edge id=":n2_5_6" routing_wh="0"/>
        <edge id=":n3_0_0" routing_wh="0"/>
        <edge id=":n3_0_1" routing_wh="0"/>
        <edge id=":n3_0_2" routing_wh="0"/>
        <edge id=":n3_0_3" routing_wh="0"/>
        <edge id=":n3_0_4" routing_wh="0.03240280604167815"/>
        <edge id=":n3_0_5" routing_wh="0.03240280604167815"/>
        <edge id=":n3_0_6" routing_wh="0"/>
        <edge id=":n3_1_0" routing_wh="1.1340982114583151"/>
        <edge id=":n3_1_1" routing_wh="0.7128617329166607"/>
        <edge id=":n3_1_10" routing_wh="0.5508477027083669"/>
        <edge id=":n3_1_11" routing_wh="0.5508477027083669"/>
        <edge id=":n3_1_12" routing_wh="0"/>
        <edge id=":n3_1_13" routing_wh="0"/>
        <edge id=":n3_1_2" routing_wh="1.1340982114583151"/>
        <edge id=":n3_1_3" routing_wh="0.4212364785416543"/>
        <edge id=":n3_1_4" routing_wh="0.4212364785416543"/>
        <edge id=":n3_1_5" routing_wh="0"/>
        <edge id=":n3_1_6" routing_wh="0"/>
        <edge id=":n3_1_7" routing_wh="0"/>
        <edge id=":n3_1_8" routing_wh="0"/>
        <edge id=":n3_1_9" routing_wh="0.1296112241667126"/>
        <edge id=":n3_2_0" routing_wh="0"/>
        <edge id=":n3_2_1" routing_wh="0"/>
        <edge id=":n3_2_10" routing_wh="0"/>
        <edge id=":n3_2_11" routing_wh="0"/>
        <edge id=":n3_2_13" routing_wh="0"/>
        <edge id=":n3_2_14" routing_wh="0"/>
        <edge id=":n3_2_15" routing_wh="0"/>
        <edge id=":n3_2_2" routing_wh="0"/>
        <edge id=":n3_2_3" routing_wh="0"/>
        <edge id=":n3_2_4" routing_wh="0"/>
        <edge id=":n3_2_6" routing_wh="0"/>
        <edge id=":n3_2_7" routing_wh="0"/>
        <edge id=":n3_2_8" routing_wh="0"/>
        <edge id=":n3_2_9" routing_wh="0"/>
        <edge id=":n3_3_0" routing_wh="0"/>
        <edge id=":n3_3_1" routing_wh="0"/>
        <edge id=":n3_3_10" routing_wh="0"/>
        <edge id=":n3_3_11" routing_wh="0"/>
        <edge id=":n3_3_12" routing_wh="0"/>
        <edge id=":n3_3_13" routing_wh="0"/>
        <edge id=":n3_3_14" routing_wh="0"/>
        <edge id=":n3_3_15" routing_wh="0"/>
        <edge id=":n3_3_16" routing_wh="0"/>
        <edge id=":n3_3_17" routing_wh="0"/>
        <edge id=":n3_3_18" routing_wh="0"/>
        <edge id=":n3_3_19" routing_wh="0"/>
        <edge id=":n3_3_2" routing_wh="0"/>
        <edge id=":n3_3_20" routing_wh="5.093005690189845"/>
        <edge id=":n3_3_21" routing_wh="3.303020223547121"/>
        <edge id=":n3_3_22" routing_wh="6.356740919541302"/>
        <edge id=":n3_3_23" routing_wh="6.338987911525526"/>
        <edge id=":n3_3_24" routing_wh="5.753485679169106"/>
        <edge id=":n3_3_25" routing_wh="0"/>
        <edge id=":n3_3_26" routing_wh="0"/>
        <edge id=":n3_3_27" routing_wh="0"/>
        <edge id=":n3_3_28" routing_wh="0"/>
        <edge id=":n3_3_29" routing_wh="0"/>
        <edge id=":n3_3_3" routing_wh="0"/>
        <edge id=":n3_3_30" routing_wh="0"/>
        <edge id=":n3_3_31" routing_wh="0"/>
        <edge id=":n3_3_32" routing_wh="0"/>
        <edge id=":n3_3_33" routing_wh="0"/>
        <edge id=":n3_3_4" routing_wh="0"/>
        <edge id=":n3_3_5" routing_wh="5.112696183916644"/>
        <edge id=":n3_3_6" routing_wh="6.078640816564107"/>
        <edge id=":n3_3_7" routing_wh="6.325003452106527"/>
        <edge id=":n3_3_8" routing_wh="6.333746867870654"/>
        <edge id=":n3_3_9" routing_wh="2.972387099480337"/>
        <edge id=":n3_4_0" routing_wh="0"/>
        <edge id=":n3_4_1" routing_wh="0"/>
        <edge id=":n3_4_10" routing_wh="0.45363928458333247"/>
        <edge id=":n3_4_11" routing_wh="0"/>
        <edge id=":n3_4_12" routing_wh="0"/>
        <edge id=":n3_4_13" routing_wh="0"/>
        <edge id=":n3_4_2" routing_wh="0"/>
        <edge id=":n3_4_3" routing_wh="0"/>
        <edge id=":n3_4_4" routing_wh="0.45363928458333247"/>
        <edge id=":n3_4_5" routing_wh="0.45363928458333247"/>
        <edge id=":n3_4_6" routing_wh="1.0044869872916995"/>
        <edge id=":n3_4_7" routing_wh="0.5508477027083669"/>
        <edge id=":n3_4_8" routing_wh="1.0044869872916995"/>
        <edge id=":n3_4_9" routing_wh="0.45363928458333247"/>
        <edge id=":n3_5_0" routing_wh="0"/>
        <edge id=":n3_5_1" routing_wh="0"/>
        <edge id=":n3_5_2" routing_wh="0.12961122416668028"/>
        <edge id=":n3_5_3" routing_wh="0.19441683625000425"/>
        <edge id=":n3_5_4" routing_wh="0.06480561208332397"/>
        <edge id=":n3_5_5" routing_wh="0"/>
        <edge id=":n3_5_6" routing_wh="0"/>
        <edge id=":n4_0_0" routing_wh="0.29162525437500636"/>
        <edge id=":n4_0_1" routing_wh="0"/>
        <edge id=":n4_0_2" routing_wh="0"/>
        <edge id=":n4_0_3" routing_wh="0"/>
        <edge id=":n4_0_4" routing_wh="0.06480561208332397"/>
        <edge id=":n4_0_5" routing_wh="0.35643086645833033"/>
        <edge id=":n4_1_0" routing_wh="0"/>
        <edge id=":n4_1_1" routing_wh="0"/>
        <edge id=":n4_1_10" routing_wh="0"/>
        <edge id=":n4_1_11" routing_wh="0"/>
        <edge id=":n4_1_12" routing_wh="0"/>
        <edge id=":n4_1_13" routing_wh="0"/>
        <edge id=":n4_1_14" routing_wh="0"/>
        <edge id=":n4_1_15" routing_wh="0"/>
        <edge id=":n4_1_16" routing_wh="0"/>
        <edge id=":n4_1_17" routing_wh="0"/>
        <edge id=":n4_1_3" routing_wh="0"/>
        <edge id=":n4_1_4" routing_wh="0"/>
        <edge id=":n4_1_5" routing_wh="0"/>
        <edge id=":n4_1_6" routing_wh="0"/>
        <edge id=":n4_1_7" routing_wh="0"/>
        <edge id=":n4_1_8" routing_wh="0"/>
        <edge id=":n4_2_0" routing_wh="1.036889793333313"/>
        <edge id=":n4_2_1" routing_wh="0.6156533147916586"/>
        <edge id=":n4_2_11" routing_wh="0"/>
        <edge id=":n4_2_12" routing_wh="0"/>
        <edge id=":n4_2_13" routing_wh="0.4212364785416543"/>
        <edge id=":n4_2_15" routing_wh="0.4212364785416543"/>
        <edge id=":n4_2_16" routing_wh="0"/>
        <edge id=":n4_2_17" routing_wh="0"/>
        <edge id=":n4_2_18" routing_wh="0"/>
        <edge id=":n4_2_19" routing_wh="0"/>
        <edge id=":n4_2_3" routing_wh="1.036889793333313"/>
        <edge id=":n4_2_4" routing_wh="0.4212364785416543"/>
        <edge id=":n4_2_5" routing_wh="0.4212364785416543"/>
        <edge id=":n4_2_7" routing_wh="0"/>
        <edge id=":n4_2_8" routing_wh="0"/>
        <edge id=":n4_2_9" routing_wh="0"/>
        <edge id=":n4_3_0" routing_wh="0"/>
        <edge id=":n4_3_1" routing_wh="0.19441683625000425"/>
        <edge id=":n4_3_10" routing_wh="0"/>
        <edge id=":n4_3_11" routing_wh="0"/>
        <edge id=":n4_3_13" routing_wh="0"/>
        <edge id=":n4_3_14" routing_wh="0"/>
        <edge id=":n4_3_15" routing_wh="0"/>
        <edge id=":n4_3_16" routing_wh="0"/>
        <edge id=":n4_3_17" routing_wh="0"/>
        <edge id=":n4_3_2" routing_wh="0.19441683625000425"/>
        <edge id=":n4_3_3" routing_wh="0.3888336725000085"/>
        <edge id=":n4_3_4" routing_wh="0.19441683625000425"/>
        <edge id=":n4_3_6" routing_wh="0.3888336725000085"/>
        <edge id=":n4_3_7" routing_wh="0.19441683625000425"/>
        <edge id=":n4_3_8" routing_wh="0.19441683625000425"/>
        <edge id=":n4_3_9" routing_wh="0"/>
        <edge id=":n4_4_0" routing_wh="0.12961122416664794"/>
        <edge id=":n4_4_1" routing_wh="0.12961122416664794"/>
        <edge id=":n4_4_10" routing_wh="0.8748757631249868"/>
        <edge id=":n4_4_12" routing_wh="0.8748757631249868"/>
        <edge id=":n4_4_13" routing_wh="0.8748757631249868"/>
        <edge id=":n4_4_14" routing_wh="9.561665906648672"/>
        <edge id=":n4_4_15" routing_wh="9.182400018311032"/>
        <edge id=":n4_4_16" routing_wh="9.772485692778208"/>
        <edge id=":n4_4_17" routing_wh="10.402309447742805"/>
        <edge id=":n4_4_18" routing_wh="0.8424729570833086"/>
        <edge id=":n4_4_19" routing_wh="0.8424729570833086"/>
        <edge id=":n4_4_2" routing_wh="0.12961122416664794"/>
        <edge id=":n4_4_20" routing_wh="0.7128617329166607"/>
        <edge id=":n4_4_21" routing_wh="0.8424729570833086"/>
        <edge id=":n4_4_22" routing_wh="0"/>
        <edge id=":n4_4_23" routing_wh="0"/>
        <edge id=":n4_4_24" routing_wh="0"/>
        <edge id=":n4_4_25" routing_wh="0"/>
        <edge id=":n4_4_26" routing_wh="0"/>
        <edge id=":n4_4_27" routing_wh="0"/>
        <edge id=":n4_4_4" routing_wh="0"/>
        <edge id=":n4_4_5" routing_wh="0"/>
        <edge id=":n4_4_6" routing_wh="0"/>
        <edge id=":n4_4_7" routing_wh="0"/>
        <edge id=":n4_4_8" routing_wh="0"/>
        <edge id=":n4_4_9" routing_wh="0.7452645389583389"/>
        <edge id=":n4_5_0" routing_wh="0"/>
        <edge id=":n4_5_1" routing_wh="0"/>
        <edge id=":n4_5_2" routing_wh="0"/>
        <edge id=":n4_5_3" routing_wh="0.03240280604164582"/>
        <edge id=":n4_5_4" routing_wh="0.03240280604164582"/>
        <edge id=":n4_5_5" routing_wh="0"/>
        <edge id=":n5_0_0" routing_wh="0.5508477027083346"/>
        <edge id=":n5_0_1" routing_wh="0.3888336725000085"/>
        <edge id=":n5_0_2" routing_wh="0"/>
        <edge id=":n5_0_3" routing_wh="0"/>
        <edge id=":n5_0_4" routing_wh="0"/>
        <edge id=":n5_0_5" routing_wh="0.1620140302083261"/>
        <edge id=":n5_0_6" routing_wh="0"/>
        <edge id=":n5_1_0" routing_wh="0"/>
        <edge id=":n5_1_1" routing_wh="0"/>
        <edge id=":n5_1_10" routing_wh="0"/>
        <edge id=":n5_1_11" routing_wh="0"/>
        <edge id=":n5_1_12" routing_wh="0"/>
        <edge id=":n5_1_13" routing_wh="0"/>
        <edge id=":n5_1_2" routing_wh="0"/>
        <edge id=":n5_1_3" routing_wh="0"/>
        <edge id=":n5_1_4" routing_wh="0"/>
        <edge id=":n5_1_5" routing_wh="0"/>
        <edge id=":n5_1_6" routing_wh="0"/>
        <edge id=":n5_1_7" routing_wh="0"/>
        <edge id=":n5_1_8" routing_wh="0"/>
        <edge id=":n5_1_9" routing_wh="0"/>
        <edge id=":n5_2_0" routing_wh="0"/>
        <edge id=":n5_2_1" routing_wh="0"/>
        <edge id=":n5_2_10" routing_wh="0"/>
        <edge id=":n5_2_11" routing_wh="0"/>
        <edge id=":n5_2_12" routing_wh="0"/>
        <edge id=":n5_2_13" routing_wh="0"/>
        <edge id=":n5_2_14" routing_wh="0"/>
        <edge id=":n5_2_15" routing_wh="0"/>
        <edge id=":n5_2_3" routing_wh="0"/>
        <edge id=":n5_2_4" routing_wh="0"/>
        <edge id=":n5_2_5" routing_wh="0"/>
        <edge id=":n5_2_6" routing_wh="0"/>
        <edge id=":n5_2_7" routing_wh="0"/>
        <edge id=":n5_2_8" routing_wh="0"/>
        <edge id=":n5_3_0" routing_wh="0"/>
        <edge id=":n5_3_1" routing_wh="0.03240280604164582"/>
        <edge id=":n5_3_10" routing_wh="0"/>
        <edge id=":n5_3_11" routing_wh="0"/>
        <edge id=":n5_3_12" routing_wh="0"/>
        <edge id=":n5_3_13" routing_wh="0"/>
        <edge id=":n5_3_2" routing_wh="0.03240280604164582"/>
        <edge id=":n5_3_3" routing_wh="0.25922244833332825"/>
        <edge id=":n5_3_4" routing_wh="0.22681964229168242"/>
        <edge id=":n5_3_5" routing_wh="0.25922244833332825"/>
        <edge id=":n5_3_6" routing_wh="0.1944168362499719"/>
        <edge id=":n5_3_7" routing_wh="0.1944168362499719"/>
        <edge id=":n5_3_8" routing_wh="0.1620140302083261"/>
        <edge id=":n5_3_9" routing_wh="0"/>
        <edge id=":n5_4_0" routing_wh="0"/>
        <edge id=":n5_4_1" routing_wh="0"/>
        <edge id=":n5_4_10" routing_wh="0.03240280604164582"/>
        <edge id=":n5_4_11" routing_wh="0.03240280604164582"/>
        <edge id=":n5_4_12" routing_wh="0"/>
        <edge id=":n5_4_13" routing_wh="0"/>
        <edge id=":n5_4_2" routing_wh="0"/>
        <edge id=":n5_4_3" routing_wh="0"/>
        <edge id=":n5_4_4" routing_wh="0"/>
        <edge id=":n5_4_5" routing_wh="0"/>
        <edge id=":n5_4_6" routing_wh="0"/>
        <edge id=":n5_4_7" routing_wh="0"/>
        <edge id=":n5_4_8" routing_wh="0"/>
        <edge id=":n5_4_9" routing_wh="0.03240280604164582"/>
        <edge id=":n5_5_0" routing_wh="0"/>
        <edge id=":n5_5_1" routing_wh="0"/>
        <edge id=":n5_5_2" routing_wh="0"/>
        <edge id=":n5_5_3" routing_wh="0"/>
        <edge id=":n5_5_4" routing_wh="0"/>
        <edge id=":n5_5_5" routing_wh="0"/>
        <edge id=":n5_5_6" routing_wh="0"/>
        <edge id=":n6_0_0" routing_wh="0"/>
        <edge id=":n6_0_1" routing_wh="0"/>
        <edge id=":n6_1_0" routing_wh="0.25922244833332825"/>
        <edge id=":n6_1_1" routing_wh="0"/>
        <edge id=":n6_1_2" routing_wh="0"/>
        <edge id=":n6_1_3" routing_wh="0"/>
        <edge id=":n6_1_4" routing_wh="0"/>
        <edge id=":n6_1_5" routing_wh="0.6804589268750149"/>
        <edge id=":n6_1_6" routing_wh="0"/>
        <edge id=":n6_2_0" routing_wh="0"/>
        <edge id=":n6_2_1" routing_wh="0"/>
        <edge id=":n6_2_2" routing_wh="0"/>
        <edge id=":n6_2_3" routing_wh="0.3888336724999762"/>
        <edge id=":n6_2_4" routing_wh="0.5184448966666565"/>
        <edge id=":n6_2_5" routing_wh="0.12961122416668028"/>
        <edge id=":n6_3_0" routing_wh="0"/>
        <edge id=":n6_3_1" routing_wh="0"/>
        <edge id=":n6_3_2" routing_wh="0"/>
        <edge id=":n6_3_3" routing_wh="0"/>
        <edge id=":n6_3_4" routing_wh="0"/>
        <edge id=":n6_3_5" routing_wh="0"/>
        <edge id=":n6_3_6" routing_wh="0"/>
        <edge id=":n6_4_0" routing_wh="0"/>
        <edge id=":n6_4_1" routing_wh="0"/>
        <edge id=":n6_4_2" routing_wh="0"/>
        <edge id=":n6_4_3" routing_wh="0"/>
        <edge id=":n6_4_4" routing_wh="0"/>
        <edge id=":n6_4_5" routing_wh="0"/>
        <edge id=":n6_4_6" routing_wh="0"/>
        <edge id=":n6_5_0" routing_wh="0"/>
        <edge id=":n6_5_1" routing_wh="0"/>
    </interval>
</meandata>
