<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.indoorar</groupId>
    <artifactId>indoorar-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <artifactId>indoorar-gltf</artifactId>
  <name>IndoorAR glTF: the glTF 2.0 model, .glb reading and writing</name>


  <dependencies>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-common</artifactId></dependency>
    <!-- the JSON chunk is read and written with Jackson's streaming parser and generator (the same
         version as gis's jackson-databind, which brings it) -->
    <dependency><groupId>com.fasterxml.jackson.core</groupId><artifactId>jackson-core</artifactId><version>${jackson.version}</version></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <!-- tests only: read the written files back with jME's own glTF loader -->
    <dependency><groupId>org.jmonkeyengine</groupId><artifactId>jme3-core</artifactId><scope>test</scope></dependency>
    <dependency><groupId>org.jmonkeyengine</groupId><artifactId>jme3-desktop</artifactId><scope>test</scope></dependency>
    <dependency><groupId>org.jmonkeyengine</groupId><artifactId>jme3-plugins</artifactId><scope>test</scope></dependency>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-common</artifactId><type>test-jar</type><scope>test</scope></dependency>
    <dependency><groupId>com.code-intelligence</groupId><artifactId>jazzer-junit</artifactId><scope>test</scope></dependency>
  </dependencies>
</project>
