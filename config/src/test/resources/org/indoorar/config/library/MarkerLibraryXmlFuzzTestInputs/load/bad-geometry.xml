<?xml version="1.0" encoding="UTF-8"?>
<MarkerLibrary xmlns="urn:indoorar:marker-library:2" crs="EPSG:32188" dictionary="DICT_4X4_50">
    <Marker>
        <MarkerId>3</MarkerId>
        <LinkID>A</LinkID>
        <Caption></Caption>
        <PatternSideDimension>-1</PatternSideDimension>
        <AbsoluteLocationInWorld x="NaN" y="INF" z="1e400"/>
        <NormalVector x="0" y="0" z="0"/>
        <UpDirection x="1" y="0" z="0"/>
        <DirectionVector x="0" y="0" z="0"/>
    </Marker>
    <Marker>
        <MarkerId>3</MarkerId>
        <LinkID>B</LinkID>
        <Caption>x</Caption>
        <PatternSideDimension>100</PatternSideDimension>
        <AbsoluteLocationInWorld x="1" y="2" z="3"/>
        <NormalVector x="1" y="0" z="0"/>
        <UpDirection x="1" y="0.01" z="0"/>
        <DirectionVector x="0" y="0" z="1"/>
    </Marker>
</MarkerLibrary>
