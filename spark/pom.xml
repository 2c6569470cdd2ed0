<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
	xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
	xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
	<modelVersion>4.0.0</modelVersion>

	<!-- A separate project so the Fiji plugin jar never carries Spark. No pom-scijava parent: its enforcer
	     rules (banned duplicate classes, release checks) do not fit a Spark job jar. -->
	<groupId>org.overlaplens</groupId>
	<artifactId>overlap-lens-spark</artifactId>
	<version>0.1.0-SNAPSHOT</version>
	<name>Overlap Lens on Apache Spark</name>
	<description>Runs OverlapLens estimate distributed over a Spark cluster: features and matches on executors, the fit on the driver.</description>

	<properties>
		<project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
		<maven.compiler.release>11</maven.compiler.release>
		<!-- One Spark line: 3.5.x on Scala 2.12 (runs on Java 17 with the add-opens below). -->
		<spark.version>3.5.6</spark.version>
		<scala.binary.version>2.12</scala.binary.version>
		<overlaplens.version>0.1.0-SNAPSHOT</overlaplens.version>
		<!-- Java 17 closes the JDK internals Spark reflects into; the same list as Spark's own launcher. -->
		<spark.addOpens>--add-opens=java.base/java.lang=ALL-UNNAMED --add-opens=java.base/java.lang.invoke=ALL-UNNAMED --add-opens=java.base/java.lang.reflect=ALL-UNNAMED --add-opens=java.base/java.io=ALL-UNNAMED --add-opens=java.base/java.net=ALL-UNNAMED --add-opens=java.base/java.nio=ALL-UNNAMED --add-opens=java.base/java.util=ALL-UNNAMED --add-opens=java.base/java.util.concurrent=ALL-UNNAMED --add-opens=java.base/java.util.concurrent.atomic=ALL-UNNAMED --add-opens=java.base/jdk.internal.ref=ALL-UNNAMED --add-opens=java.base/sun.nio.ch=ALL-UNNAMED --add-opens=java.base/sun.nio.cs=ALL-UNNAMED --add-opens=java.base/sun.security.action=ALL-UNNAMED --add-opens=java.base/sun.util.calendar=ALL-UNNAMED</spark.addOpens>
		<!-- The same list as a manifest attribute (module/package, opened to the unnamed module). -->
		<spark.manifestOpens>java.base/java.lang java.base/java.lang.invoke java.base/java.lang.reflect java.base/java.io java.base/java.net java.base/java.nio java.base/java.util java.base/java.util.concurrent java.base/java.util.concurrent.atomic java.base/jdk.internal.ref java.base/sun.nio.ch java.base/sun.nio.cs java.base/sun.security.action java.base/sun.util.calendar</spark.manifestOpens>
	</properties>

	<dependencyManagement>
		<dependencies>
			<!-- Spark logs through slf4j 2 (log4j-slf4j2-impl); avro's nearer slf4j 1.7 would silence it -->
			<dependency>
				<groupId>org.slf4j</groupId>
				<artifactId>slf4j-api</artifactId>
				<version>2.0.7</version>
			</dependency>
		</dependencies>
	</dependencyManagement>

	<dependencies>
		<dependency>
			<groupId>org.overlaplens</groupId>
			<artifactId>Overlap_Lens</artifactId>
			<version>${overlaplens.version}</version>
		</dependency>
		<!-- The plugin leaves these to Fiji (provided scope there); the job jar must carry them. -->
		<dependency>
			<groupId>net.imagej</groupId>
			<artifactId>ij</artifactId>
			<version>1.54p</version>
		</dependency>
		<dependency>
			<groupId>org.apache.commons</groupId>
			<artifactId>commons-math3</artifactId>
			<version>3.6.1</version>
		</dependency>
		<dependency>
			<groupId>com.google.code.gson</groupId>
			<artifactId>gson</artifactId>
			<!-- the version pom-scijava 45.1.0 manages for the plugin (util.Json reads JSON through it) -->
			<version>2.14.0</version>
		</dependency>
		<dependency>
			<groupId>info.picocli</groupId>
			<artifactId>picocli</artifactId>
			<version>4.7.7</version>
		</dependency>
		<!-- Provided by spark-submit on a cluster; for java -jar with a local master the shade below includes it. -->
		<dependency>
			<groupId>org.apache.spark</groupId>
			<artifactId>spark-core_${scala.binary.version}</artifactId>
			<version>${spark.version}</version>
		</dependency>

		<dependency>
			<groupId>org.junit.jupiter</groupId>
			<artifactId>junit-jupiter-api</artifactId>
			<version>5.13.4</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.junit.jupiter</groupId>
			<artifactId>junit-jupiter-engine</artifactId>
			<version>5.13.4</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.junit.platform</groupId>
			<artifactId>junit-platform-launcher</artifactId>
			<version>1.13.4</version>
			<scope>test</scope>
		</dependency>
	</dependencies>

	<build>
		<plugins>
			<!-- versions pinned to those the main project's build already uses -->
			<plugin>
				<artifactId>maven-clean-plugin</artifactId>
				<version>3.4.1</version>
			</plugin>
			<plugin>
				<artifactId>maven-resources-plugin</artifactId>
				<version>3.3.1</version>
			</plugin>
			<plugin>
				<artifactId>maven-install-plugin</artifactId>
				<version>3.1.4</version>
			</plugin>
			<plugin>
				<artifactId>maven-compiler-plugin</artifactId>
				<version>3.14.0</version>
			</plugin>
			<!-- A SPARK_HOME for the tests' local-cluster: executors are child JVMs started by Spark's launcher,
			     which takes its class path from SPARK_HOME/jars (the job's own classes come from target/classes). -->
			<plugin>
				<artifactId>maven-dependency-plugin</artifactId>
				<version>3.8.1</version>
				<executions>
					<execution>
						<id>spark-home-for-tests</id>
						<phase>process-test-resources</phase>
						<goals>
							<goal>copy-dependencies</goal>
						</goals>
						<configuration>
							<outputDirectory>${project.build.directory}/spark-home/jars</outputDirectory>
							<includeScope>runtime</includeScope>
						</configuration>
					</execution>
				</executions>
			</plugin>
			<plugin>
				<artifactId>maven-surefire-plugin</artifactId>
				<version>3.5.3</version>
				<configuration>
					<argLine>-Xmx2g -Djava.awt.headless=true ${spark.addOpens}</argLine>
					<trimStackTrace>true</trimStackTrace>
					<environmentVariables>
						<SPARK_HOME>${project.build.directory}/spark-home</SPARK_HOME>
						<SPARK_SCALA_VERSION>${scala.binary.version}</SPARK_SCALA_VERSION>
					</environmentVariables>
				</configuration>
			</plugin>
			<plugin>
				<artifactId>maven-jar-plugin</artifactId>
				<version>3.4.2</version>
			</plugin>
			<plugin>
				<artifactId>maven-shade-plugin</artifactId>
				<version>3.6.0</version>
				<executions>
					<execution>
						<phase>package</phase>
						<goals>
							<goal>shade</goal>
						</goals>
						<configuration>
							<finalName>overlap-lens-spark</finalName>
							<shadedArtifactAttached>false</shadedArtifactAttached>
							<createDependencyReducedPom>false</createDependencyReducedPom>
							<filters>
								<filter>
									<artifact>*:*</artifact>
									<excludes>
										<exclude>META-INF/*.SF</exclude>
										<exclude>META-INF/*.DSA</exclude>
										<exclude>META-INF/*.RSA</exclude>
										<exclude>module-info.class</exclude>
										<exclude>META-INF/versions/*/module-info.class</exclude>
									</excludes>
								</filter>
							</filters>
							<transformers>
								<transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer" />
								<transformer implementation="org.apache.maven.plugins.shade.resource.AppendingTransformer">
									<resource>reference.conf</resource>
								</transformer>
								<transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
									<mainClass>org.overlaplens.spark.SparkMain</mainClass>
									<!-- java -jar reads these (JEP 261) so the job runs on Java 17 without flags;
									     spark-submit adds the same opens itself -->
									<manifestEntries>
										<Add-Opens>${spark.manifestOpens}</Add-Opens>
										<!-- log4j 2 finds its Java 9+ classes only in a multi-release jar -->
										<Multi-Release>true</Multi-Release>
									</manifestEntries>
								</transformer>
							</transformers>
						</configuration>
					</execution>
				</executions>
			</plugin>
		</plugins>
	</build>
</project>
