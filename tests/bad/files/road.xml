<?xml version="1.0" encoding="UTF-8"?>
<!-- Test alignments written by tests/data/landxml/make_alignments.py (mpmath). -->
<LandXML xmlns="http://www.landxml.org/schema/LandXML-1.2" version="1.2">
  <Units><Metric linearUnit="meter" areaUnit="squareMeter" volumeUnit="cubicMeter" angularUnit="decimal degrees"/></Units>
  <Alignments>
  <Alignment name="Main St" staStart="0.0" length="490.00000000000000">
    <CoordGeom>
      <Line staStart="0.0" length="120.00000000000000"><Start>4810123.456 612345.678</Start><End>4810227.3790484541326 612405.678</End></Line>
      <Spiral rot="cw" spiType="clothoid" staStart="120.00000000000000" length="60.000000000000000" radiusStart="INF" radiusEnd="250.00000000000000"><Start>4810227.3790484541326 612405.678</Start><PI>4810262.0462299006771 612425.69310654020806</PI><End>4810278.0670316731312 612437.7111528932216</End></Spiral>
      <Curve rot="cw" crvType="arc" staStart="180.00000000000000" radius="250.00000000000000" length="150.00000000000000"><Start>4810278.0670316731312 612437.7111528932216</Start><Center>4810128.0474990275697 612637.69650191861224</Center><End>4810364.7841843685227 612557.34887087837191</End><PI>4810339.929749517517 612484.11763248998803</PI></Curve>
      <Spiral rot="cw" spiType="clothoid" staStart="330.00000000000000" length="60.000000000000000" radiusStart="250.00000000000000" radiusEnd="INF"><Start>4810364.7841843685227 612557.34887087837191</Start><PI>4810371.2208232325954 612576.31381769371937</PI><End>4810379.4557667442096 612615.48783541751226</End></Spiral>
      <Line staStart="390.00000000000000" length="100.00000000000000"><Start>4810379.4557667442096 612615.48783541751226</Start><End>4810400.0275870716988 612713.34896257438443</End></Line>
    </CoordGeom>
  </Alignment>
  <Alignment name="Side Rd" staStart="1000.0" length="120.00000000000000">
    <CoordGeom>
      <Line staStart="0.0" length="40.000000000000000"><Start>4810000.0 612400.0</Start><End>4809989.6472381958992 612438.63703305156273</End></Line>
      <Curve rot="ccw" crvType="arc" staStart="40.000000000000000" radius="35.000000000000000" length="50.000000000000000"><Start>4809989.6472381958992 612438.63703305156273</Start><Center>4810023.4546421160166 612447.69569963015096</Center><End>4810009.6953793994782 612479.87772395270215</End><PI>4809981.7932998235149 612467.94833009681547</PI></Curve>
      <Line staStart="90.000000000000000" length="30.000000000000000"><Start>4810009.6953793994782 612479.87772395270215</Start><End>4810037.2799716759506 612491.67137770973506</End></Line>
    </CoordGeom>
  </Alignment>
  </Alignments>
</LandXML>
