<?xml version="1.0"?>
<!DOCTYPE opencv_storage [
<!ENTITY a0 "lol">
<!ENTITY a1 "&a0;&a0;&a0;&a0;&a0;&a0;&a0;&a0;&a0;&a0;">
<!ENTITY a2 "&a1;&a1;&a1;&a1;&a1;&a1;&a1;&a1;&a1;&a1;">
<!ENTITY a3 "&a2;&a2;&a2;&a2;&a2;&a2;&a2;&a2;&a2;&a2;">
]>
<opencv_storage><image_width>&a3;</image_width></opencv_storage>
