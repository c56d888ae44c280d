<?xml version="1.0"?>
<!DOCTYPE MarkerLibrary [
 <!ENTITY x SYSTEM "file:///etc/passwd">
]>
<MarkerLibrary>
  <Marker><PatternFileName>&x;</PatternFileName><LinkID>L</></Marker>
</MarkerLibrary>
