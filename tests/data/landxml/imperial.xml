<?xml version="1.0" encoding="UTF-8"?>
<!-- Test alignments written by tests/data/landxml/make_alignments.py (mpmath). -->
<LandXML xmlns="http://www.landxml.org/schema/LandXML-1.2" version="1.2">
  <Units><Imperial linearUnit="USSurveyFoot" areaUnit="squareFoot" volumeUnit="cubicYard" angularUnit="decimal degrees"/></Units>
  <Alignments>
  <Alignment name="Route 9" staStart="100.00000000000000" length="853.01666666666667">
    <CoordGeom>
      <Line staStart="0.0" length="164.04166666666667"><Start>600000.0 2000000.0</Start><End>600161.54950515037763 1999971.5144635218873</End></Line>
      <Spiral rot="ccw" spiType="clothoid" staStart="164.04166666666667" length="131.23333333333333" radiusStart="INF" radiusEnd="590.55000000000000"><Start>600161.54950515037763 1999971.5144635218873</Start><PI>600247.76502480461487 1999956.3123412510443</PI><End>600289.78637346719936 1999943.9717194983185</End></Spiral>
      <Curve rot="ccw" crvType="arc" staStart="295.27500000000000" radius="590.55000000000000" length="262.46666666666667"><Start>600289.78637346719936 1999943.9717194983185</Start><Center>600123.38388153283834 1999377.3505822487142</Center><End>600517.2426800264141 1999817.3784783521282</End><PI>600417.81664700542453 1999906.3724222620532</PI></Curve>
      <Spiral rot="ccw" spiType="clothoid" staStart="557.74166666666667" length="131.23333333333333" radiusStart="590.55000000000000" radiusEnd="INF"><Start>600517.2426800264141 1999817.3784783521282</Start><PI>600549.8757119199626 1999788.1694058214746</PI><End>600608.23085714262899 1999722.9091776818998</End></Spiral>
      <Line staStart="688.97500000000000" length="164.04166666666667"><Start>600608.23085714262899 1999722.9091776818998</Start><End>600717.57595964282436 1999600.6254217615015</End></Line>
    </CoordGeom>
  </Alignment>
  </Alignments>
</LandXML>
