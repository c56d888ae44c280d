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
  <artifactId>indoorar-common</artifactId>
  <name>IndoorAR common: the shared vocabulary (geometry, poses, the pose CSV, the site frame, input errors, atomic writes); depends on no other module</name>

  <dependencies>
    <dependency><groupId>org.joml</groupId><artifactId>joml</artifactId></dependency>
  </dependencies>

  <build>
    <plugins>
      <!-- the test helpers (shared real data) are a test jar that every module's tests use -->
      <plugin><groupId>org.apache.maven.plugins</groupId><artifactId>maven-jar-plugin</artifactId>
        <executions><execution><goals><goal>test-jar</goal></goals>
          <!-- made (empty) even when the tests are skipped (maven.test.skip, as the launcher builds
               the tools), so that the modules that use it in their tests still resolve -->
          <configuration><skip>false</skip></configuration>
        </execution></executions>
      </plugin>
    </plugins>
  </build>
</project>
