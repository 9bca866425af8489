<?xml version='1.0' encoding='utf-8'?>
<openrocket version="1.8" creator="rollres fuzz seed">
  <rocket>
    <name>Seed</name>
    <motorconfiguration configid="c1" default="true"><stage number="0" active="true"/></motorconfiguration>
    <referencetype>maximum</referencetype>
    <subcomponents>
      <stage>
        <name>Sustainer</name>
        <subcomponents>
          <nosecone>
            <name>Nose</name>
            <material type="bulk" density="1050.0">Polystyrene</material>
            <finish>normal</finish>
            <length>0.1</length><thickness>0.002</thickness><shape>ogive</shape><shapeparameter>1.0</shapeparameter>
            <aftradius>0.0125</aftradius><aftshoulderradius>0.0115</aftshoulderradius><aftshoulderlength>0.02</aftshoulderlength>
            <aftshoulderthickness>0.002</aftshoulderthickness><aftshouldercapped>true</aftshouldercapped>
          </nosecone>
          <bodytube>
            <name>Body</name>
            <material type="bulk" density="680.0">Cardboard</material>
            <finish>normal</finish>
            <length>0.3</length><thickness>0.001</thickness><radius>auto 0.0125</radius>
            <subcomponents>
              <parachute><name>Chute</name><axialoffset method="top">0.03</axialoffset><packedlength>0.04</packedlength>
                <packedradius>0.009</packedradius><material type="surface" density="0.067">Ripstop</material>
                <diameter>0.3</diameter><linecount>6</linecount><linelength>0.3</linelength>
                <linematerial type="line" density="0.0018">Cord</linematerial></parachute>
              <masscomponent><name>Wadding</name><axialoffset method="top">0.08</axialoffset><packedlength>0.03</packedlength>
                <mass>0.002</mass></masscomponent>
              <launchlug><name>Lug</name><instancecount>1</instancecount><axialoffset method="middle">0.0</axialoffset>
                <material type="bulk" density="680.0">Cardboard</material><radius>0.0035</radius><length>0.035</length>
                <thickness>0.001</thickness></launchlug>
              <trapezoidfinset><name>Fins</name><fincount>3</fincount><rotation>0.0</rotation>
                <axialoffset method="bottom">0.0</axialoffset><material type="bulk" density="680.0">Cardboard</material>
                <thickness>0.002</thickness><crosssection>rounded</crosssection><cant>0.5</cant>
                <rootchord>0.05</rootchord><tipchord>0.03</tipchord><sweeplength>0.02</sweeplength><height>0.03</height>
              </trapezoidfinset>
              <centeringring><name>Ring</name><axialoffset method="bottom">-0.045</axialoffset>
                <material type="bulk" density="680.0">Cardboard</material><length>0.002</length>
                <outerradius>auto</outerradius><innerradius>auto</innerradius></centeringring>
              <innertube><name>Mount</name><axialoffset method="bottom">0.005</axialoffset>
                <material type="bulk" density="680.0">Cardboard</material><length>0.075</length>
                <outerradius>0.0095</outerradius><thickness>0.0005</thickness><clusterconfiguration>single</clusterconfiguration>
                <motormount><overhang>0.003</overhang>
                  <motor configid="c1"><manufacturer>Test</manufacturer><designation>C6</designation>
                    <diameter>0.018</diameter><length>0.07</length></motor>
                </motormount>
                <subcomponents>
                  <engineblock><name>Block</name><axialoffset method="top">0.002</axialoffset>
                    <material type="bulk" density="680.0">Cardboard</material><length>0.005</length>
                    <outerradius>auto</outerradius><thickness>0.003</thickness></engineblock>
                </subcomponents>
              </innertube>
            </subcomponents>
          </bodytube>
        </subcomponents>
      </stage>
    </subcomponents>
  </rocket>
  <simulations>
    <simulation status="uptodate">
      <name>Simulation 1</name>
      <conditions><configid>c1</configid><launchrodlength>1.0</launchrodlength><launchrodangle>0.0</launchrodangle>
        <launchaltitude>0.0</launchaltitude></conditions>
      <flightdata>
        <databranch name="Sustainer" types="Time,Altitude,Total velocity,Mass,Motor mass,Longitudinal moment of inertia,Rotational moment of inertia,CG location,Thrust,Mach number,Angle of attack,Axial drag coefficient,CP location,Stability margin calibers,Normal force coefficient,Roll rate">
          <datapoint>0,0,0,0.07,0.024,0.001,1.0e-5,0.26,0,0,0,0,NaN,NaN,NaN,0</datapoint>
          <datapoint>0.2,1,18,0.069,0.023,0.001,1.0e-5,0.258,10,0.053,0.01,0.7,0.31,2.0,0.1,0</datapoint>
          <datapoint>1.0,40,60,0.064,0.018,0.00098,9.9e-6,0.25,4,0.18,0.001,0.62,0.319,2.8,0.01,0</datapoint>
          <datapoint>1.9,110,90,0.06,0.014,0.00095,9.8e-6,0.24,0,0.26,0.0005,0.63,0.32,3.2,0.005,0</datapoint>
          <datapoint>5.0,280,30,0.06,0.014,0.00095,9.8e-6,0.24,0,0.09,0.001,0.62,0.319,3.2,0.006,0</datapoint>
          <datapoint>7.0,310,2,0.06,0.014,0.00095,9.8e-6,0.24,0,0.006,0.1,0.9,0.3,3.0,0.1,0</datapoint>
          <event time="0" type="launch"/><event time="0.1" type="liftoff"/><event time="0.2" type="launchrod"/>
          <event time="1.86" type="burnout"/><event time="7.0" type="apogee"/>
        </databranch>
      </flightdata>
    </simulation>
  </simulations>
</openrocket>
