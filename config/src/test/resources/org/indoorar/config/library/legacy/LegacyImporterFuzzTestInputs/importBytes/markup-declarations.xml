<MarkerLibrary>
  <!ENTITY x "y">
  <![CDATA[ a > b ]]>
</MarkerLibrary>
