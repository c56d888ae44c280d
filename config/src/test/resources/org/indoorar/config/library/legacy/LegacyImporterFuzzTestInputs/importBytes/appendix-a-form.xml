<?xml version="1.0" encoding="utf-8" ?>
<MarkerLibrary xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
xsi:noNamespaceSchemaLocation="Markers.xsd">
  <Marker>
    <PatternFileName>C:/Resources/data/pattern/4x4_384_47.patt</PatternFileName>
    <LinkID>5125</>
    <PatternSideDimension> 115 </>
    <AbosoluteLocationInWorld>
      <x> 298700.412</x>
      <y> 72.689</y>
      <z> -5039511.305</z>
    </AbosoluteLocationInWorld>
    <NormalVector><x> -0.836 </x><y> 0.0 </y><z> -0.548 </z></NormalVector>
    <UpDirection><x> 0 </x><y> 1 </y><z> 0 </z></UpDirection>
    <DirectionVector><x> 0.0</x><y> 1.0</y><z> 0.0</z></DirectionVector>
    <Translation><x> 0.0 </x><y> 0.0 </y><z> 0.0 </z></Translation>
    <Rotation><x> 0.0 </x><y> 0.0 </y><z> 0.0 </z></Rotation>
    <Scale><x> 0.0 </x><y> 0.0 </y><z> 0.0 </z></Scale>
  </Marker>
<Marker>
<PatternFileName>C:/Resources/data/pattern/4x4_384_91.patt</PatternFileName>
  <LinkID>ElevatorCorner</>
  <PatternSideDimension> 115 </>
  <AbbsoluteLocationInWorld>
    <x> 298696.60836248304 </x>
    <y> 73.15966358270978 </y>
    <z> -5039515.23124213 </z>
  </AbbsoluteLocationInWorld>
  <NormalVector><x> 0.0</x><y> 0.0</y><z> 1.0</z></NormalVector>
  <UpDirection><x> 0.0 </x><y> 1.0 </y><z> 0.0 </z></UpDirection>
</Marker>
</MarkerLibrary>
