<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE MarkerLibrary [ <!ENTITY x SYSTEM "file:///etc/passwd"> ]>
<MarkerLibrary xmlns="urn:indoorar:marker-library:2" crs="EPSG:32188" dictionary="DICT_4X4_50">
    <Marker>
        <MarkerId>0</MarkerId>
        <LinkID>&x;</LinkID>
        <Caption>Corridor 7 east</Caption>
        <PatternSideDimension>200.0</PatternSideDimension>
        <AbsoluteLocationInWorld x="298700.0" y="5039511.6" z="71.5"/>
        <NormalVector x="1.0" y="0.0" z="0.0"/>
        <UpDirection x="0.0" y="0.0" z="1.0"/>
        <DirectionVector x="0.0" y="0.0" z="1.0"/>
    </Marker>
</MarkerLibrary>
