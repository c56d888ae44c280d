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
  <artifactId>indoorar-tracking</artifactId>
  <name>IndoorAR tracking: video, ArUco detection, pose in the world</name>

  <dependencies>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-common</artifactId></dependency>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-config</artifactId></dependency>
    <dependency><groupId>org.openpnp</groupId><artifactId>opencv</artifactId></dependency>
    <dependency><groupId>org.joml</groupId><artifactId>joml</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-common</artifactId><type>test-jar</type><scope>test</scope></dependency>
    <!-- Fuzz tests. Jazzer's own JUnit (5.9) is left out: the build's JUnit is newer, and two versions of it on the
         test class path break the launcher. -->
    <dependency><groupId>com.code-intelligence</groupId><artifactId>jazzer-junit</artifactId><scope>test</scope></dependency>
  </dependencies>
</project>
