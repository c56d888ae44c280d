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
  <artifactId>indoorar-gis</artifactId>
  <name>IndoorAR GIS: building layers, CRS, extrusion, 2D maps, track layers</name>

  <dependencies>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-common</artifactId></dependency>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-gltf</artifactId></dependency>
    <dependency><groupId>org.locationtech.jts</groupId><artifactId>jts-core</artifactId></dependency>
    <dependency><groupId>org.locationtech.jts.io</groupId><artifactId>jts-io-common</artifactId></dependency>
    <dependency><groupId>org.locationtech.proj4j</groupId><artifactId>proj4j</artifactId></dependency>
    <dependency><groupId>org.locationtech.proj4j</groupId><artifactId>proj4j-epsg</artifactId></dependency>
    <dependency><groupId>mil.nga.geopackage</groupId><artifactId>geopackage</artifactId>
      <exclusions>
        <!-- geopackage ships a no-op SLF4J binding; the app chooses the binding (Logback). -->
        <exclusion><groupId>org.slf4j</groupId><artifactId>slf4j-nop</artifactId></exclusion>
      </exclusions>
    </dependency>
    <!-- Already on the class path through geopackage (sf-geojson); declared because the GeoJSON
         reader uses its streaming parser directly (line and column in error messages). -->
    <dependency><groupId>com.fasterxml.jackson.core</groupId><artifactId>jackson-databind</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <dependency><groupId>org.indoorar</groupId><artifactId>indoorar-common</artifactId><type>test-jar</type><scope>test</scope></dependency>
    <!-- Coverage-guided fuzz tests of the readers; under plain mvn verify they replay their seeds. -->
    <dependency><groupId>com.code-intelligence</groupId><artifactId>jazzer-junit</artifactId><scope>test</scope></dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <systemPropertyVariables>
            <!-- gis draws maps with Java2D only, never on a screen: test it headless, as the CLI runs. -->
            <java.awt.headless>true</java.awt.headless>
          </systemPropertyVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
