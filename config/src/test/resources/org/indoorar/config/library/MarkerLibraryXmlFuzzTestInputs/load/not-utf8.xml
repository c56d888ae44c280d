<?xml version="1.0"?>
<MarkerLibrary xmlns="urn:indoorar:marker-library:2">café</MarkerLibrary>
