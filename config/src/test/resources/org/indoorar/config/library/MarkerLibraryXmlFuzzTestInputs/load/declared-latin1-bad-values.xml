<?xml version="1.0" encoding="ISO-8859-1"?>
<MarkerLibrary xmlns="urn:indoorar:marker-library:2" dictionary="DICT_9X9_1">
<Marker><MarkerId>99999999999999999999</MarkerId></Marker></MarkerLibrary>
