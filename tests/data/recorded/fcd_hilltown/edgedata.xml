<?xml version="1.0" encoding="UTF-8"?>
<!-- sumo-roadload: energy_wh is the measured battery energy per edge traversal [Wh]; route with the duarouter options weight-files (this file) and weight-attribute routing_wh: the energy of vType 'ev_car' (measured, else the static model) reduced by a potential, never negative, on every normal and internal edge -->
<meandata>
    <interval begin="0.00" end="200.00" id="roadload">
        <edge id="n0_0ton0_1" routing_wh="27.79788243950237" energy_wh="27.830285" wh_per_km="169.2758" traversals="4" traveltime="13.300" sampledSeconds="53.20"/>
        <edge id="n0_0ton1_0" routing_wh="51.008963546806726" energy_wh="51.008964" wh_per_km="298.2934" traversals="4" traveltime="12.600" sampledSeconds="50.40"/>
        <edge id="n0_1ton0_0" routing_wh="0" energy_wh="-13.636176" wh_per_km="-81.6687" traversals="3" traveltime="12.933" sampledSeconds="38.80"/>
        <edge id="n0_1ton0_2" routing_wh="19.267115794919775" energy_wh="19.364324" wh_per_km="121.1147" traversals="3" traveltime="14.333" sampledSeconds="43.00"/>
        <edge id="n0_1ton1_1" routing_wh="23.540074151215933" energy_wh="23.993713" wh_per_km="199.4292" traversals="4" traveltime="11.700" sampledSeconds="46.80"/>
        <edge id="n0_2ton0_1" routing_wh="24.541371759052936" energy_wh="24.379358" wh_per_km="153.4428" traversals="5" traveltime="12.640" sampledSeconds="63.20"/>
        <edge id="n0_2ton0_3" routing_wh="28.959895486538294" energy_wh="29.121910" wh_per_km="173.5241" traversals="1" traveltime="13.800" sampledSeconds="13.80"/>
        <edge id="n0_2ton1_2" routing_wh="57.19737239121963" energy_wh="61.506946" wh_per_km="356.5277" traversals="3" traveltime="13.067" sampledSeconds="39.20"/>
        <edge id="n0_3ton0_2" routing_wh="18.51226494756285" energy_wh="18.415057" wh_per_km="109.6493" traversals="6" traveltime="13.600" sampledSeconds="81.60"/>
        <edge id="n0_3ton0_4" routing_wh="4.839303187753876" energy_wh="5.811387" wh_per_km="35.3522" traversals="2" traveltime="14.200" sampledSeconds="28.40"/>
        <edge id="n0_3ton1_3" routing_wh="14.564821895064492" energy_wh="25.030928" wh_per_km="145.4966" traversals="3" traveltime="16.000" sampledSeconds="48.00"/>
        <edge id="n0_4ton0_3" routing_wh="24.405878532757306" energy_wh="23.336586" wh_per_km="138.4358" traversals="4" traveltime="12.300" sampledSeconds="49.20"/>
        <edge id="n0_4ton0_5" routing_wh="10.151409345534555" energy_wh="9.308936" wh_per_km="58.2473" traversals="3" traveltime="12.867" sampledSeconds="38.60"/>
        <edge id="n0_4ton1_4" routing_wh="43.348259097515864" energy_wh="71.635909" wh_per_km="418.3529" traversals="4" traveltime="16.000" sampledSeconds="64.00"/>
        <edge id="n0_5ton0_4" routing_wh="40.44194672591136" energy_wh="41.381628" wh_per_km="241.1322" traversals="4" traveltime="13.700" sampledSeconds="54.80"/>
        <edge id="n0_5ton1_5" routing_wh="36.56770531490468" energy_wh="43.987948" wh_per_km="291.6443" traversals="6" traveltime="11.267" sampledSeconds="67.60"/>
        <edge id="n1_0ton0_0" routing_wh="0" energy_wh="-16.867093" wh_per_km="-102.2908" traversals="2" traveltime="13.100" sampledSeconds="26.20"/>
        <edge id="n1_0ton1_1" routing_wh="40.00103355139188" energy_wh="40.454673" wh_per_km="247.2317" traversals="2" traveltime="14.700" sampledSeconds="29.40"/>
        <edge id="n1_0ton2_0" routing_wh="19.556381101755065" energy_wh="19.621187" wh_per_km="133.7365" traversals="7" traveltime="10.971" sampledSeconds="76.80"/>
        <edge id="n1_1ton0_1" routing_wh="1.332193330025525" energy_wh="0.910957" wh_per_km="5.5913" traversals="1" traveltime="16.400" sampledSeconds="16.40"/>
        <edge id="n1_1ton1_0" routing_wh="11.393778847950934" energy_wh="10.907737" wh_per_km="67.6475" traversals="2" traveltime="16.500" sampledSeconds="33.00"/>
        <edge id="n1_1ton1_2" routing_wh="15.467293429054637" energy_wh="19.485241" wh_per_km="128.9317" traversals="3" traveltime="15.667" sampledSeconds="47.00"/>
        <edge id="n1_1ton2_1" routing_wh="3.7194846488450883" energy_wh="5.922875" wh_per_km="36.8019" traversals="3" traveltime="19.867" sampledSeconds="59.60"/>
        <edge id="n1_1ton2_2" routing_wh="37.70499907045143" traversals="0" traveltime="19.347"/>
        <edge id="n1_2ton0_2" routing_wh="9.715528187708717" energy_wh="5.438358" wh_per_km="37.2674" traversals="3" traveltime="12.000" sampledSeconds="36.00"/>
        <edge id="n1_2ton1_1" routing_wh="17.753430374722427" energy_wh="13.962302" wh_per_km="86.7610" traversals="2" traveltime="15.800" sampledSeconds="31.60"/>
        <edge id="n1_2ton1_3" routing_wh="31.392048793681088" energy_wh="37.580985" wh_per_km="206.6227" traversals="2" traveltime="18.800" sampledSeconds="37.60"/>
        <edge id="n1_2ton2_2" routing_wh="48.30364795947544" energy_wh="74.258296" wh_per_km="472.6987" traversals="10" traveltime="29.460" sampledSeconds="294.60"/>
        <edge id="n1_3ton0_3" routing_wh="5.67726354238157" energy_wh="-4.594426" wh_per_km="-26.7670" traversals="2" traveltime="14.600" sampledSeconds="29.20"/>
        <edge id="n1_3ton1_2" routing_wh="12.552369091511517" energy_wh="7.205906" wh_per_km="39.0243" traversals="7" traveltime="21.257" sampledSeconds="148.80"/>
        <edge id="n1_3ton1_4" routing_wh="12.692949609135932" energy_wh="31.616188" wh_per_km="204.5526" traversals="3" traveltime="15.600" sampledSeconds="46.80"/>
        <edge id="n1_3ton2_3" routing_wh="38.23532203043573" energy_wh="76.470633" wh_per_km="474.0129" traversals="4" traveltime="16.300" sampledSeconds="65.20"/>
        <edge id="n1_4ton0_4" routing_wh="7.391775553397023" energy_wh="-20.474638" wh_per_km="-122.9278" traversals="4" traveltime="14.550" sampledSeconds="58.20"/>
        <edge id="n1_4ton1_3" routing_wh="17.17191184632517" energy_wh="-1.524507" wh_per_km="-11.4909" traversals="6" traveltime="15.233" sampledSeconds="91.40"/>
        <edge id="n1_4ton1_5" routing_wh="13.646413938709893" energy_wh="-7.707035" wh_per_km="-46.0073" traversals="4" traveltime="16.050" sampledSeconds="64.20"/>
        <edge id="n1_4ton2_4" routing_wh="18.79607695827162" energy_wh="10.630570" wh_per_km="83.3745" traversals="5" traveltime="11.760" sampledSeconds="58.80"/>
        <edge id="n1_5ton0_5" routing_wh="10.783514441672624" energy_wh="3.006841" wh_per_km="18.2925" traversals="4" traveltime="12.350" sampledSeconds="49.40"/>
        <edge id="n1_5ton1_4" routing_wh="36.5054990403632" energy_wh="58.215379" wh_per_km="345.7329" traversals="4" traveltime="19.600" sampledSeconds="78.40"/>
        <edge id="n1_5ton2_5" routing_wh="17.260928639974292" energy_wh="12.303299" wh_per_km="80.0588" traversals="13" traveltime="11.754" sampledSeconds="152.80"/>
        <edge id="n2_0ton1_0" routing_wh="4.135185180898761" energy_wh="4.070380" wh_per_km="24.2065" traversals="3" traveltime="12.000" sampledSeconds="36.00"/>
        <edge id="n2_0ton2_1" routing_wh="25.5462532833542" energy_wh="27.911658" wh_per_km="185.1640" traversals="4" traveltime="14.700" sampledSeconds="58.80"/>
        <edge id="n2_0ton3_0" routing_wh="18.446410873903954" energy_wh="18.478814" wh_per_km="109.2557" traversals="5" traveltime="12.840" sampledSeconds="64.20"/>
        <edge id="n2_1ton1_1" routing_wh="21.071195637630115" energy_wh="19.256638" wh_per_km="117.6555" traversals="3" traveltime="16.000" sampledSeconds="48.00"/>
        <edge id="n2_1ton2_0" routing_wh="3.4259489765492526" energy_wh="0.866127" wh_per_km="7.8685" traversals="3" traveltime="9.867" sampledSeconds="29.60"/>
        <edge id="n2_1ton2_2" routing_wh="26.747994673863328" energy_wh="54.711616" wh_per_km="330.2539" traversals="6" traveltime="32.800" sampledSeconds="196.80"/>
        <edge id="n2_1ton3_1" routing_wh="23.04206300360488" energy_wh="25.148245" wh_per_km="211.9450" traversals="4" traveltime="12.250" sampledSeconds="49.00"/>
        <edge id="n2_2ton1_1" routing_wh="10.749243620408185" traversals="0" traveltime="19.347"/>
        <edge id="n2_2ton1_2" routing_wh="14.28835619679045" energy_wh="-11.180249" wh_per_km="-74.8755" traversals="4" traveltime="12.100" sampledSeconds="48.40"/>
        <edge id="n2_2ton2_1" routing_wh="10.923835963922587" energy_wh="-16.294521" wh_per_km="-91.0506" traversals="6" traveltime="16.467" sampledSeconds="98.80"/>
        <edge id="n2_2ton2_3" routing_wh="33.829652802809484" energy_wh="52.299252" wh_per_km="322.1798" traversals="4" traveltime="17.350" sampledSeconds="69.40"/>
        <edge id="n2_2ton3_2" routing_wh="32.9761247573379" energy_wh="38.095768" wh_per_km="237.2934" traversals="7" traveltime="12.229" sampledSeconds="85.60"/>
        <edge id="n2_2ton3_3" routing_wh="37.99409247354844" traversals="0" traveltime="19.446"/>
        <edge id="n2_3ton1_3" routing_wh="8.698531831646118" energy_wh="-29.407168" wh_per_km="-174.3365" traversals="2" traveltime="13.900" sampledSeconds="27.80"/>
        <edge id="n2_3ton2_2" routing_wh="19.663273796022388" energy_wh="1.193674" wh_per_km="6.7789" traversals="4" traveltime="33.400" sampledSeconds="133.60"/>
        <edge id="n2_3ton2_4" routing_wh="17.120524011070486" energy_wh="-10.907903" wh_per_km="-74.2764" traversals="3" traveltime="13.000" sampledSeconds="39.00"/>
        <edge id="n2_3ton3_3" routing_wh="30.78369064181644" energy_wh="32.209414" wh_per_km="188.3802" traversals="3" traveltime="17.333" sampledSeconds="52.00"/>
        <edge id="n2_4ton1_4" routing_wh="14.171731482714325" energy_wh="23.341726" wh_per_km="153.0402" traversals="3" traveltime="13.467" sampledSeconds="40.40"/>
        <edge id="n2_4ton2_3" routing_wh="46.59584408149063" energy_wh="75.077911" wh_per_km="490.4386" traversals="3" traveltime="14.467" sampledSeconds="43.40"/>
        <edge id="n2_4ton2_5" routing_wh="7.045061069690067" traversals="0" traveltime="14.332"/>
        <edge id="n2_4ton3_4" routing_wh="19.14330973379109" energy_wh="11.172219" wh_per_km="60.7630" traversals="5" traveltime="16.920" sampledSeconds="84.60"/>
        <edge id="n2_5ton1_5" routing_wh="3.097891103239496" energy_wh="9.157216" wh_per_km="60.3971" traversals="6" traveltime="13.467" sampledSeconds="80.80"/>
        <edge id="n2_5ton2_4" routing_wh="56.63141068493598" energy_wh="75.101010" wh_per_km="431.7888" traversals="2" traveltime="16.900" sampledSeconds="33.80"/>
        <edge id="n2_5ton3_5" routing_wh="4.2154250865482625" energy_wh="2.109243" wh_per_km="12.5609" traversals="12" traveltime="12.883" sampledSeconds="154.60"/>
        <edge id="n3_0ton2_0" routing_wh="12.088173279390805" energy_wh="12.055770" wh_per_km="73.2498" traversals="6" traveltime="12.700" sampledSeconds="76.20"/>
        <edge id="n3_0ton3_1" routing_wh="38.03954192561675" energy_wh="41.927879" wh_per_km="263.6168" traversals="4" traveltime="14.050" sampledSeconds="56.20"/>
        <edge id="n3_0ton4_0" routing_wh="9.834842497009433" energy_wh="10.709718" wh_per_km="63.5713" traversals="5" traveltime="14.760" sampledSeconds="73.80"/>
        <edge id="n3_1ton2_1" routing_wh="16.01749738345801" energy_wh="14.948205" wh_per_km="111.3679" traversals="2" traveltime="12.500" sampledSeconds="25.00"/>
        <edge id="n3_1ton3_0" routing_wh="2.3220360366785022" energy_wh="-1.955134" wh_per_km="-11.5860" traversals="2" traveltime="17.900" sampledSeconds="35.80"/>
        <edge id="n3_1ton3_2" routing_wh="32.04961811938033" energy_wh="63.577548" wh_per_km="478.8159" traversals="4" traveltime="11.950" sampledSeconds="47.80"/>
        <edge id="n3_1ton4_1" routing_wh="9.50344664697256" energy_wh="19.386302" wh_per_km="118.9183" traversals="1" traveltime="19.800" sampledSeconds="19.80"/>
        <edge id="n3_2ton2_2" routing_wh="27.44173866552545" energy_wh="22.322095" wh_per_km="200.4595" traversals="8" traveltime="27.400" sampledSeconds="219.20"/>
        <edge id="n3_2ton3_1" routing_wh="6.906369343457162" energy_wh="-23.487463" wh_per_km="-135.9224" traversals="1" traveltime="16.000" sampledSeconds="16.00"/>
        <edge id="n3_2ton3_3" routing_wh="32.034010664842654" energy_wh="46.809690" wh_per_km="297.6679" traversals="2" traveltime="15.100" sampledSeconds="30.20"/>
        <edge id="n3_2ton4_2" routing_wh="17.69744819085027" energy_wh="-1.614624" wh_per_km="-12.0406" traversals="6" traveltime="32.867" sampledSeconds="197.20"/>
        <edge id="n3_3ton2_2" routing_wh="21.807844219607627" traversals="0" traveltime="19.446"/>
        <edge id="n3_3ton2_3" routing_wh="19.076104676656037" energy_wh="17.650381" wh_per_km="134.5778" traversals="4" traveltime="11.200" sampledSeconds="44.80"/>
        <edge id="n3_3ton3_2" routing_wh="8.567780880173279" energy_wh="-6.207899" wh_per_km="-42.4089" traversals="5" traveltime="13.880" sampledSeconds="69.40"/>
        <edge id="n3_3ton3_4" routing_wh="8.520378474664273" energy_wh="-29.455710" wh_per_km="-171.4347" traversals="2" traveltime="16.200" sampledSeconds="32.40"/>
        <edge id="n3_3ton4_3" routing_wh="9.045493060922551" energy_wh="-32.332890" wh_per_km="-257.0609" traversals="4" traveltime="13.800" sampledSeconds="55.20"/>
        <edge id="n3_3ton4_4" routing_wh="10.00808140896534" traversals="0" traveltime="19.158"/>
        <edge id="n3_4ton2_4" routing_wh="19.12691247400396" energy_wh="27.648850" wh_per_km="155.8507" traversals="2" traveltime="15.900" sampledSeconds="31.80"/>
        <edge id="n3_4ton3_3" routing_wh="41.79456606742509" energy_wh="80.224294" wh_per_km="432.3270" traversals="6" traveltime="17.600" sampledSeconds="105.60"/>
        <edge id="n3_4ton3_5" routing_wh="12.586928949689677" energy_wh="1.634781" wh_per_km="10.8813" traversals="2" traveltime="15.700" sampledSeconds="31.40"/>
        <edge id="n3_4ton4_4" routing_wh="0" energy_wh="-10.923390" wh_per_km="-79.5608" traversals="6" traveltime="31.533" sampledSeconds="189.20"/>
        <edge id="n3_5ton2_5" routing_wh="11.283439064000818" energy_wh="12.935982" wh_per_km="75.9411" traversals="3" traveltime="10.733" sampledSeconds="32.20"/>
        <edge id="n3_5ton3_4" routing_wh="39.325327347408354" energy_wh="50.925532" wh_per_km="318.0757" traversals="4" traveltime="15.500" sampledSeconds="62.00"/>
        <edge id="n3_5ton4_5" routing_wh="0" energy_wh="-4.930063" wh_per_km="-30.3268" traversals="9" traveltime="13.622" sampledSeconds="122.60"/>
        <edge id="n4_0ton3_0" routing_wh="27.68504170097065" energy_wh="26.518541" wh_per_km="160.1614" traversals="5" traveltime="12.280" sampledSeconds="61.40"/>
        <edge id="n4_0ton4_1" routing_wh="56.62472240635923" energy_wh="69.521039" wh_per_km="454.4605" traversals="7" traveltime="15.800" sampledSeconds="110.60"/>
        <edge id="n4_0ton5_0" routing_wh="21.00311916569871" energy_wh="22.202023" wh_per_km="134.2035" traversals="4" traveltime="15.750" sampledSeconds="63.00"/>
        <edge id="n4_1ton3_1" routing_wh="24.64621017257075" energy_wh="15.184591" wh_per_km="94.1564" traversals="6" traveltime="15.133" sampledSeconds="90.80"/>
        <edge id="n4_1ton4_0" routing_wh="0" energy_wh="-13.616940" wh_per_km="-104.7580" traversals="4" traveltime="11.000" sampledSeconds="44.00"/>
        <edge id="n4_1ton4_2" routing_wh="25.015502745787515" energy_wh="27.769741" wh_per_km="146.3735" traversals="7" traveltime="33.943" sampledSeconds="237.60"/>
        <edge id="n4_1ton5_1" routing_wh="28.735036488388747" traversals="0" traveltime="14.741"/>
        <edge id="n4_2ton3_2" routing_wh="51.4013790129707" energy_wh="70.292215" wh_per_km="408.8502" traversals="10" traveltime="12.940" sampledSeconds="129.40"/>
        <edge id="n4_2ton4_1" routing_wh="14.56292700259246" energy_wh="12.229925" wh_per_km="68.8291" traversals="7" traveltime="23.200" sampledSeconds="162.40"/>
        <edge id="n4_2ton4_3" routing_wh="32.58243806368932" energy_wh="25.486224" wh_per_km="180.1338" traversals="11" traveltime="24.927" sampledSeconds="274.20"/>
        <edge id="n4_2ton5_2" routing_wh="20.51706478151476" energy_wh="23.854554" wh_per_km="149.5955" traversals="6" traveltime="12.567" sampledSeconds="75.40"/>
        <edge id="n4_3ton3_3" routing_wh="50.133841546472055" energy_wh="91.706642" wh_per_km="558.6938" traversals="4" traveltime="16.100" sampledSeconds="64.40"/>
        <edge id="n4_3ton4_2" routing_wh="16.60864538893825" energy_wh="24.514930" wh_per_km="163.1950" traversals="14" traveltime="19.643" sampledSeconds="275.00"/>
        <edge id="n4_3ton4_4" routing_wh="15.326423429901707" energy_wh="9.655932" wh_per_km="66.3227" traversals="7" traveltime="30.429" sampledSeconds="213.00"/>
        <edge id="n4_3ton5_3" routing_wh="34.44623709625666" energy_wh="26.766772" wh_per_km="180.5923" traversals="2" traveltime="14.500" sampledSeconds="29.00"/>
        <edge id="n4_4ton3_3" routing_wh="50.06340348403474" traversals="0" traveltime="19.158"/>
        <edge id="n4_4ton3_4" routing_wh="12.795796602939445" energy_wh="22.289819" wh_per_km="226.5882" traversals="7" traveltime="9.200" sampledSeconds="64.40"/>
        <edge id="n4_4ton4_3" routing_wh="33.85241940359137" energy_wh="40.203369" wh_per_km="261.1384" traversals="13" traveltime="29.154" sampledSeconds="379.00"/>
        <edge id="n4_4ton4_5" routing_wh="35.47320413193676" energy_wh="33.269813" wh_per_km="211.9238" traversals="2" traveltime="13.700" sampledSeconds="27.40"/>
        <edge id="n4_4ton5_4" routing_wh="13.611165559970278" energy_wh="11.278164" wh_per_km="92.0554" traversals="5" traveltime="11.640" sampledSeconds="58.20"/>
        <edge id="n4_5ton3_5" routing_wh="39.03324120503937" energy_wh="39.616492" wh_per_km="241.2149" traversals="3" traveltime="10.400" sampledSeconds="31.20"/>
        <edge id="n4_5ton4_4" routing_wh="54.505208671945795" energy_wh="56.870614" wh_per_km="340.9354" traversals="11" traveltime="25.109" sampledSeconds="276.20"/>
        <edge id="n4_5ton5_5" routing_wh="23.918076554868836" energy_wh="23.756063" wh_per_km="154.6098" traversals="2" traveltime="12.800" sampledSeconds="25.60"/>
        <edge id="n5_0ton4_0" routing_wh="19.375840136007383" energy_wh="18.630576" wh_per_km="110.5125" traversals="7" traveltime="13.343" sampledSeconds="93.40"/>
        <edge id="n5_0ton5_1" routing_wh="45.84648219996342" energy_wh="77.471621" wh_per_km="462.6660" traversals="4" traveltime="14.450" sampledSeconds="57.80"/>
        <edge id="n5_0ton6_0" routing_wh="4.729169987274484" energy_wh="2.720196" wh_per_km="23.8366" traversals="3" traveltime="9.400" sampledSeconds="28.20"/>
        <edge id="n5_1ton4_1" routing_wh="23.122396312948666" energy_wh="3.356685" wh_per_km="19.3185" traversals="3" traveltime="16.733" sampledSeconds="50.20"/>
        <edge id="n5_1ton5_0" routing_wh="0" energy_wh="-33.990425" wh_per_km="-202.9272" traversals="2" traveltime="16.000" sampledSeconds="32.00"/>
        <edge id="n5_1ton5_2" routing_wh="21.319481559307256" energy_wh="7.224261" wh_per_km="43.9716" traversals="5" traveltime="15.360" sampledSeconds="76.80"/>
        <edge id="n5_1ton6_1" routing_wh="9.013021640236293" energy_wh="-21.542824" wh_per_km="-134.7435" traversals="3" traveltime="14.000" sampledSeconds="42.00"/>
        <edge id="n5_2ton4_2" routing_wh="28.82526330753193" energy_wh="26.524664" wh_per_km="176.1736" traversals="13" traveltime="28.631" sampledSeconds="372.20"/>
        <edge id="n5_2ton5_1" routing_wh="25.16346775434099" energy_wh="39.258688" wh_per_km="254.3039" traversals="4" traveltime="14.650" sampledSeconds="58.60"/>
        <edge id="n5_2ton5_3" routing_wh="22.884217086427913" energy_wh="4.447020" wh_per_km="37.6593" traversals="3" traveltime="9.733" sampledSeconds="29.20"/>
        <edge id="n5_2ton6_2" routing_wh="0" energy_wh="-25.830976" wh_per_km="-177.9115" traversals="7" traveltime="11.800" sampledSeconds="82.60"/>
        <edge id="n5_3ton4_3" routing_wh="26.523673563365193" energy_wh="34.591972" wh_per_km="212.6635" traversals="5" traveltime="28.760" sampledSeconds="143.80"/>
        <edge id="n5_3ton5_2" routing_wh="5.8062207063665845" energy_wh="24.502640" wh_per_km="159.4075" traversals="3" traveltime="13.267" sampledSeconds="39.80"/>
        <edge id="n5_3ton5_4" routing_wh="7.620182241131485" energy_wh="6.874918" wh_per_km="39.4187" traversals="2" traveltime="35.300" sampledSeconds="70.60"/>
        <edge id="n5_3ton6_3" routing_wh="1.1404942344707707" energy_wh="0.330424" wh_per_km="2.1033" traversals="1" traveltime="17.000" sampledSeconds="17.00"/>
        <edge id="n5_4ton4_4" routing_wh="26.640643323628137" energy_wh="28.876437" wh_per_km="196.5766" traversals="11" traveltime="41.218" sampledSeconds="453.40"/>
        <edge id="n5_4ton5_3" routing_wh="14.961574052343689" energy_wh="15.674436" wh_per_km="93.9386" traversals="4" traveltime="15.050" sampledSeconds="60.20"/>
        <edge id="n5_4ton5_5" routing_wh="22.98010269056828" energy_wh="22.850491" wh_per_km="133.3889" traversals="2" traveltime="17.300" sampledSeconds="34.60"/>
        <edge id="n5_4ton6_4" routing_wh="2.9176073656374526" energy_wh="2.787996" wh_per_km="20.9656" traversals="4" traveltime="12.850" sampledSeconds="51.40"/>
        <edge id="n5_5ton4_5" routing_wh="24.766668546057108" energy_wh="24.896280" wh_per_km="151.9191" traversals="5" traveltime="12.080" sampledSeconds="60.40"/>
        <edge id="n5_5ton5_4" routing_wh="6.971246605631762" energy_wh="7.100858" wh_per_km="60.1540" traversals="3" traveltime="11.000" sampledSeconds="33.00"/>
        <edge id="n5_5ton6_5" routing_wh="14.388573021336997" traversals="0" traveltime="11.508"/>
        <edge id="n6_0ton5_0" routing_wh="46.06913734124762" energy_wh="47.883694" wh_per_km="283.5894" traversals="5" traveltime="13.200" sampledSeconds="66.00"/>
        <edge id="n6_0ton6_1" routing_wh="45.82760811886482" energy_wh="48.063402" wh_per_km="280.9979" traversals="3" traveltime="12.933" sampledSeconds="38.80"/>
        <edge id="n6_1ton5_1" routing_wh="31.440202248543322" energy_wh="62.676507" wh_per_km="390.3745" traversals="2" traveltime="15.700" sampledSeconds="31.40"/>
        <edge id="n6_1ton6_0" routing_wh="0" energy_wh="-25.085493" wh_per_km="-156.8319" traversals="3" traveltime="11.800" sampledSeconds="35.40"/>
        <edge id="n6_1ton6_2" routing_wh="17.872860057470103" energy_wh="17.257207" wh_per_km="107.5335" traversals="5" traveltime="12.680" sampledSeconds="63.40"/>
        <edge id="n6_2ton5_2" routing_wh="60.00634611001969" energy_wh="78.151917" wh_per_km="480.1495" traversals="7" traveltime="12.543" sampledSeconds="87.80"/>
        <edge id="n6_2ton6_1" routing_wh="32.11800484057957" energy_wh="33.381714" wh_per_km="224.3178" traversals="3" traveltime="11.667" sampledSeconds="35.00"/>
        <edge id="n6_2ton6_3" routing_wh="36.0547093287417" energy_wh="34.304958" wh_per_km="211.7140" traversals="5" traveltime="13.400" sampledSeconds="67.00"/>
        <edge id="n6_3ton5_3" routing_wh="37.86247630178232" energy_wh="38.704949" wh_per_km="272.5963" traversals="3" traveltime="12.867" sampledSeconds="38.60"/>
        <edge id="n6_3ton6_2" routing_wh="4.112779368784042" energy_wh="5.473697" wh_per_km="34.2373" traversals="3" traveltime="14.000" sampledSeconds="42.00"/>
        <edge id="n6_3ton6_4" routing_wh="0" energy_wh="-0.682374" wh_per_km="-4.0363" traversals="3" traveltime="17.533" sampledSeconds="52.60"/>
        <edge id="n6_4ton5_4" routing_wh="23.24259239563404" energy_wh="23.372204" wh_per_km="141.8268" traversals="8" traveltime="15.600" sampledSeconds="124.80"/>
        <edge id="n6_4ton6_3" routing_wh="29.116968988747526" energy_wh="29.149372" wh_per_km="178.2116" traversals="3" traveltime="13.133" sampledSeconds="39.40"/>
        <edge id="n6_4ton6_5" routing_wh="0.3361144995619901" energy_wh="0.336114" wh_per_km="2.0509" traversals="3" traveltime="12.133" sampledSeconds="36.40"/>
        <edge id="n6_5ton5_5" routing_wh="57.42785541503359" energy_wh="57.427855" wh_per_km="347.4252" traversals="4" traveltime="11.300" sampledSeconds="45.20"/>
        <edge id="n6_5ton6_4" routing_wh="0" energy_wh="-2.224047" wh_per_km="-13.4778" traversals="3" traveltime="12.333" sampledSeconds="37.00"/>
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
        <edge id=":n0_4_2" routing_wh="0.4212364785416543"/>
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
        <edge id=":n1_1_6" routing_wh="5.839176857908994"/>
        <edge id=":n1_1_7" routing_wh="5.895860550166091"/>
        <edge id=":n1_1_8" routing_wh="0.1620140302083261"/>
        <edge id=":n1_1_9" routing_wh="0.1620140302083261"/>
        <edge id=":n1_2_0" routing_wh="0.9396813752083755"/>
        <edge id=":n1_2_1" routing_wh="0.972084181249987"/>
        <edge id=":n1_2_10" routing_wh="0"/>
        <edge id=":n1_2_11" routing_wh="0"/>
        <edge id=":n1_2_13" routing_wh="0"/>
        <edge id=":n1_2_14" routing_wh="0"/>
        <edge id=":n1_2_15" routing_wh="0"/>
        <edge id=":n1_2_2" routing_wh="0.972084181249989"/>
        <edge id=":n1_2_3" routing_wh="0.48604209062494597"/>
        <edge id=":n1_2_4" routing_wh="0.45363928458333247"/>
        <edge id=":n1_2_6" routing_wh="0.48604209062494397"/>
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
        <edge id=":n2_2_22" routing_wh="10.19157482227304"/>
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
        <edge id=":n2_5_2" routing_wh="4.316996615185392"/>
        <edge id=":n2_5_3" routing_wh="5.858415121598226"/>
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
        <edge id=":n3_3_20" routing_wh="5.0930056901898455"/>
        <edge id=":n3_3_21" routing_wh="6.164996896673603"/>
        <edge id=":n3_3_22" routing_wh="6.356740919541302"/>
        <edge id=":n3_3_23" routing_wh="6.338987911525526"/>
        <edge id=":n3_3_24" routing_wh="5.753485679169111"/>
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
        <edge id=":n3_3_6" routing_wh="6.0786408165641115"/>
        <edge id=":n3_3_7" routing_wh="6.325003452106527"/>
        <edge id=":n3_3_8" routing_wh="6.333746867870655"/>
        <edge id=":n3_3_9" routing_wh="5.83436377260682"/>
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
        <edge id=":n3_4_7" routing_wh="0"/>
        <edge id=":n3_4_8" routing_wh="1.0044869872916995"/>
        <edge id=":n3_4_9" routing_wh="0.45363928458333247"/>
        <edge id=":n3_5_0" routing_wh="0"/>
        <edge id=":n3_5_1" routing_wh="0"/>
        <edge id=":n3_5_2" routing_wh="0"/>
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
        <edge id=":n4_4_15" routing_wh="9.182400018311034"/>
        <edge id=":n4_4_16" routing_wh="9.772485692778206"/>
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
        <edge id=":n5_1_10" routing_wh="5.615099885322436"/>
        <edge id=":n5_1_11" routing_wh="5.501837486364073"/>
        <edge id=":n5_1_12" routing_wh="0"/>
        <edge id=":n5_1_13" routing_wh="0"/>
        <edge id=":n5_1_2" routing_wh="0"/>
        <edge id=":n5_1_3" routing_wh="0"/>
        <edge id=":n5_1_4" routing_wh="0"/>
        <edge id=":n5_1_5" routing_wh="0"/>
        <edge id=":n5_1_6" routing_wh="0"/>
        <edge id=":n5_1_7" routing_wh="0"/>
        <edge id=":n5_1_8" routing_wh="0"/>
        <edge id=":n5_1_9" routing_wh="2.1444376834644774"/>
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
