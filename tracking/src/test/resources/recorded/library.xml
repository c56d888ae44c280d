<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<MarkerLibrary xmlns="urn:indoorar:marker-library:2" crs="EPSG:32188" dictionary="DICT_4X4_50">
    <Marker>
        <MarkerId>3</MarkerId>
        <LinkID>corridor-A</LinkID>
        <Caption>Corridor A</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="300010.0" y="5040001.2" z="31.5"/>
        <NormalVector x="0.0" y="-1.0" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="1.0" y="0.0" z="0.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>7</MarkerId>
        <LinkID>corridor-B</LinkID>
        <Caption>Corridor B</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="300011.19999999995" y="5040001.2" z="31.5"/>
        <NormalVector x="0.0" y="-1.0" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="1.0" y="0.0" z="0.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
</MarkerLibrary>
