<configuration>
  <!-- Tools print their results on stdout; the log goes to stderr, warnings and above unless
       -Dindoorar.log=debug (or info) is given. -->
  <appender name="STDERR" class="ch.qos.logback.core.ConsoleAppender">
    <target>System.err</target>
    <encoder><pattern>%-5level %logger{20}: %msg%n</pattern></encoder>
  </appender>
  <root level="${indoorar.log:-warn}">
    <appender-ref ref="STDERR"/>
  </root>
</configuration>
