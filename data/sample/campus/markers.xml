<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<MarkerLibrary xmlns="urn:indoorar:marker-library:2" crs="EPSG:32188" dictionary="DICT_4X4_50">
    <Marker>
        <MarkerId>0</MarkerId>
        <LinkID>EV5-MK-00</LinkID>
        <Caption>Marker 0 by EV 5.101</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298715.5285115279" y="5039501.800168001" z="65.34999999998843"/>
        <NormalVector x="0.5591929035988699" y="0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>1</MarkerId>
        <LinkID>EV5-MK-01</LinkID>
        <Caption>Marker 1 by EV 5.105</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298707.2381358024" y="5039507.392097036" z="65.34999999998843"/>
        <NormalVector x="0.5591929035988699" y="0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>2</MarkerId>
        <LinkID>EV5-MK-02</LinkID>
        <Caption>Marker 2 by EV 5.109</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298698.94776007684" y="5039512.984026071" z="65.34999999998843"/>
        <NormalVector x="0.5591929035988699" y="0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>3</MarkerId>
        <LinkID>EV5-MK-03</LinkID>
        <Caption>Marker 3 by EV 5.113</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298690.65738435136" y="5039518.575955105" z="65.34999999998843"/>
        <NormalVector x="0.5591929035988699" y="0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>4</MarkerId>
        <LinkID>EV5-MK-04</LinkID>
        <Caption>Marker 4 by EV 5.117</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298682.3670086258" y="5039524.16788414" z="65.34999999998843"/>
        <NormalVector x="0.5591929035988699" y="0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>5</MarkerId>
        <LinkID>EV5-MK-05</LinkID>
        <Caption>Marker 5 by EV 5.119</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298678.2218207631" y="5039526.963848657" z="65.34999999998843"/>
        <NormalVector x="0.5591929035988699" y="0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>6</MarkerId>
        <LinkID>EV5-MK-06</LinkID>
        <Caption>Marker 6 by EV 5.102</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298716.8694561104" y="5039503.7882001" z="65.34999999998843"/>
        <NormalVector x="-0.5591929035988699" y="-0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>7</MarkerId>
        <LinkID>EV5-MK-07</LinkID>
        <Caption>Marker 7 by EV 5.104</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298712.72426824766" y="5039506.584164618" z="65.34999999998843"/>
        <NormalVector x="-0.5591929035988699" y="-0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>8</MarkerId>
        <LinkID>EV5-MK-08</LinkID>
        <Caption>Marker 8 by EV 5.108</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298704.4338925221" y="5039512.176093652" z="65.34999999998843"/>
        <NormalVector x="-0.5591929035988699" y="-0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>9</MarkerId>
        <LinkID>EV5-MK-09</LinkID>
        <Caption>Marker 9 by EV 5.112</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298696.1435167966" y="5039517.768022687" z="65.34999999998843"/>
        <NormalVector x="-0.5591929035988699" y="-0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>10</MarkerId>
        <LinkID>EV5-MK-10</LinkID>
        <Caption>Marker 10 by EV 5.116</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298687.8531410711" y="5039523.3599517215" z="65.34999999998843"/>
        <NormalVector x="-0.5591929035988699" y="-0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>11</MarkerId>
        <LinkID>EV5-MK-11</LinkID>
        <Caption>Marker 11 by EV 5.120</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298679.56276534556" y="5039528.951880756" z="65.34999999998843"/>
        <NormalVector x="-0.5591929035988699" y="-0.8290375724686216" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>12</MarkerId>
        <LinkID>EV5-MK-12</LinkID>
        <Caption>Marker 12 on the ceiling under supply duct S1</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298705.14189892425" y="5039509.649173009" z="66.49899999997984"/>
        <NormalVector x="0.0" y="0.0" z="-1.0"/>
        <UpDirection x="-0.8290375726135976" y="0.5591929033839342" z="0.0"/>
        <DirectionVector x="-0.8290375726135976" y="0.5591929033839342" z="0.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>13</MarkerId>
        <LinkID>EV5-MK-13</LinkID>
        <Caption>Marker 13 on the ceiling under supply duct S2</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298691.8772977634" y="5039518.596259465" z="66.49899999997984"/>
        <NormalVector x="0.0" y="0.0" z="-1.0"/>
        <UpDirection x="-0.8290375726135976" y="0.5591929033839342" z="0.0"/>
        <DirectionVector x="-0.8290375726135976" y="0.5591929033839342" z="0.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
</MarkerLibrary>
