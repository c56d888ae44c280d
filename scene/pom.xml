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
    <!-- fuzz tests; its own JUnit 5.9 would win over the build's 5.13 and break discovery -->
    <dependency>
      <groupId>com.code-intelligence</groupId><artifactId>jazzer-junit</artifactId><scope>test</scope>
      <exclusions>
        <exclusion><groupId>org.junit.jupiter</groupId><artifactId>junit-jupiter-api</artifactId></exclusion>
        <exclusion><groupId>org.junit.jupiter</groupId><artifactId>junit-jupiter-params</artifactId></exclusion>
        <exclusion><groupId>org.junit.platform</groupId><artifactId>junit-platform-commons</artifactId></exclusion>
        <exclusion><groupId>org.junit.platform</groupId><artifactId>junit-platform-launcher</artifactId></exclusion>
      </exclusions>
    </dependency>
  </dependencies>
</project>
