<?xml version="1.0" encoding="utf-8"?>
<MarkerLibrary>
  <Marker>
    <PatternFileName>patterns/room_12.patt</PatternFileName>
    <LinkID>R12</LinkID>
    <Caption>Room &amp; 12</Caption>
    <PatternSideDimension>80</PatternSideDimension>
    <AbbsoluteLocationInWorld x="298650.5" y='71.25' z="-5039490.75"/>
    <NormalVector x="0" y="0" z="1"/>
    <UpDirection x="0" y="1" z="0"/>
    <DirectionVector x="0" y="1" z="0"/>
    <Translation x="0.1" y="0.2" z="0.3"/>
    <Rotation x="0" y="0.5" z="0"/>
    <Scale x="0.5" y="0.25" z="1"/>
  </Marker>
  <Marker>
    <MarkerId>49</MarkerId>
    <LinkID>R13</LinkID>
    <PatternSideDimension>80</PatternSideDimension>
    <AbsoluteLocationInWorld x="1" y="2" z="3"/>
    <NormalVector x="0" y="0" z="1"/>
    <UpDirection x="0" y="0" z="1"/>
    <Scale x="-1" y="0" z="1"/>
  </Marker>
</MarkerLibrary>
