<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<MarkerLibrary xmlns="urn:indoorar:marker-library:2" crs="EPSG:32188" dictionary="DICT_4X4_50">
    <Marker>
        <MarkerId>0</MarkerId>
        <LinkID>CORR-7-EAST</LinkID>
        <Caption>Corridor 7 east</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298700.0" y="5039511.6" z="71.5"/>
        <NormalVector x="1.0" y="0.0" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>1</MarkerId>
        <LinkID>ROOM-705</LinkID>
        <Caption>Room 705</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298700.0" y="5039512.8" z="71.5"/>
        <NormalVector x="1.0" y="0.0" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
    <Marker>
        <MarkerId>2</MarkerId>
        <LinkID>ELEV-7</LinkID>
        <Caption>Elevators</Caption>
        <PatternSideDimension>150.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298703.5" y="5039515.0" z="71.6"/>
        <NormalVector x="0.0" y="-1.0" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
        <Translation x="0.0" y="0.0" z="0.0"/>
        <Rotation x="0.0" y="0.0" z="0.0"/>
        <Scale x="1.0" y="1.0" z="1.0"/>
    </Marker>
</MarkerLibrary>
