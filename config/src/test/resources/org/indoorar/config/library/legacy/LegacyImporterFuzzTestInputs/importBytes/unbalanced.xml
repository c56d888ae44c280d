<MarkerLibrary><Marker><LinkID>L</></></></>
<a b=c>
<