<!DOCTYPE MarkerLibrary SYSTEM "markers.dtd">
<MarkerLibrary><Marker><LinkID>L</></Marker></MarkerLibrary>
