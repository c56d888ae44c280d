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
  <artifactId>indoorar-scene</artifactId>
  <name>IndoorAR scene: VRML97 to glTF, the jME scene graph, augmentations, picking</name>

  <dependencies>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-common</artifactId></dependency>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-config</artifactId></dependency>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-gltf</artifactId></dependency>
    <dependency><groupId>org.jmonkeyengine</groupId><artifactId>jme3-core</artifactId></dependency>
    <dependency><groupId>org.jmonkeyengine</groupId><artifactId>jme3-desktop</artifactId></dependency>
    <dependency><groupId>org.jmonkeyengine</groupId><artifactId>jme3-lwjgl3</artifactId></dependency>
    <dependency><groupId>org.jmonkeyengine</groupId><artifactId>jme3-plugins</artifactId></dependency>
    <dependency><groupId>org.joml</groupId><artifactId>joml</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-common</artifactId><type>test-jar</type><scope>test</scope></dependency>
    <!-- the render-thread warden's checks are woven into jME's Spatial, Node and Geometry in tests -->
    <dependency><groupId>net.bytebuddy</groupId><artifactId>byte-buddy</artifactId><scope>test</scope></dependency>
    <dependency><groupId>net.bytebuddy</groupId><artifactId>byte-buddy-agent</artifactId><scope>test</scope></dependency>
    <dependency><groupId>com.code-intelligence</groupId><artifactId>jazzer-junit</artifactId><scope>test</scope></dependency>
  </dependencies>
</project>
