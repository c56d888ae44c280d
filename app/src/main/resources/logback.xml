<configuration>
  <!-- Tools print their results on stdout; the log goes to stderr: warnings and above, unless
       the tool is given verbose (info), or -Dindoorar.log=LEVEL / INDOORAR_LOG=LEVEL is set
       (debug, info, warn, error). java.util.logging (jMonkeyEngine, LWJGL) is routed here by
       org.indoorar.app.cli.Logging; the propagator below keeps its levels in step with these,
       so records that would be dropped are never built. -->
  <contextListener class="ch.qos.logback.classic.jul.LevelChangePropagator">
    <resetJUL>true</resetJUL>
  </contextListener>
  <appender name="STDERR" class="ch.qos.logback.core.ConsoleAppender">
    <target>System.err</target>
    <encoder><pattern>%-5level %logger{20}: %msg%n</pattern></encoder>
  </appender>
  <!-- jME's asset configuration names audio loaders (Ogg) that are not on the class path: the
       application has no audio, so "Cannot find loader ..." says nothing a user can act on. -->
  <logger name="com.jme3.asset.AssetConfig" level="error"/>
  <!-- PDFBox says on every sheet that it draws the standard Helvetica with a metric-compatible
       system font (LiberationSans) when rendering PNGs; the PDF itself names Helvetica. -->
  <logger name="org.apache.pdfbox.pdmodel.font.PDType1Font" level="error"/>
  <root level="${indoorar.log:-${INDOORAR_LOG:-warn}}">
    <appender-ref ref="STDERR"/>
  </root>
</configuration>
