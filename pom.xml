<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
	xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
	xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
	<modelVersion>4.0.0</modelVersion>

	<parent>
		<groupId>org.scijava</groupId>
		<artifactId>pom-scijava</artifactId>
		<version>45.1.0</version>
		<relativePath />
	</parent>

	<groupId>org.overlaplens</groupId>
	<artifactId>Overlap_Lens</artifactId>
	<version>0.1.0-SNAPSHOT</version>

	<name>Overlap Lens</name>
	<description>Measures the lens distortion of TEM camera tiles from their overlaps and writes the correction into TrakEM2 projects.</description>
	<url>https://github.com/overlaplens/overlap-lens</url>
	<inceptionYear>2026</inceptionYear>
	<organization>
		<name>OverlapLens</name>
		<url>https://github.com/overlaplens</url>
	</organization>
	<licenses>
		<license>
			<name>GNU General Public License v3+</name>
			<url>https://www.gnu.org/licenses/gpl-3.0.txt</url>
			<distribution>repo</distribution>
		</license>
	</licenses>

	<developers>
		<developer>
			<id>overlaplens</id>
			<name>OverlapLens developers</name>
			<roles>
				<role>founder</role>
				<role>lead</role>
				<role>developer</role>
				<role>maintainer</role>
			</roles>
		</developer>
	</developers>
	<contributors>
		<contributor>
			<name>None</name>
		</contributor>
	</contributors>

	<mailingLists>
		<mailingList>
			<name>Image.sc Forum</name>
			<archive>https://forum.image.sc/tag/overlap-lens</archive>
		</mailingList>
	</mailingLists>

	<scm>
		<connection>scm:git:https://github.com/overlaplens/overlap-lens</connection>
		<developerConnection>scm:git:git@github.com:overlaplens/overlap-lens</developerConnection>
		<tag>HEAD</tag>
		<url>https://github.com/overlaplens/overlap-lens</url>
	</scm>
	<issueManagement>
		<system>GitHub Issues</system>
		<url>https://github.com/overlaplens/overlap-lens/issues</url>
	</issueManagement>
	<ciManagement>
		<system>GitHub Actions</system>
		<url>https://github.com/overlaplens/overlap-lens/actions</url>
	</ciManagement>

	<properties>
		<package-name>org.overlaplens</package-name>
		<license.licenseName>gpl_v3</license.licenseName>
		<license.copyrightOwners>OverlapLens developers.</license.copyrightOwners>
		<project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
		<boofcv.version>1.1.7</boofcv.version>
		<jazzer.version>0.30.0</jazzer.version>
		<!-- tests that read ../shared/data find it relative to the project root -->
		<skipTests>false</skipTests>
	</properties>

	<repositories>
		<!-- Maven Central only: mpicbg and TrakEM2_ are not on it, so we own SIFT and the XML code. -->
	</repositories>

	<dependencies>
		<dependency>
			<groupId>net.imagej</groupId>
			<artifactId>ij</artifactId>
			<scope>provided</scope>
		</dependency>
		<dependency>
			<groupId>org.scijava</groupId>
			<artifactId>scijava-common</artifactId>
			<scope>provided</scope>
		</dependency>
		<dependency>
			<groupId>org.apache.commons</groupId>
			<artifactId>commons-math3</artifactId>
			<scope>provided</scope>
		</dependency>
		<!-- JSON parsing (util.Json); Fiji ships gson, the version is pom-scijava's -->
		<dependency>
			<groupId>com.google.code.gson</groupId>
			<artifactId>gson</artifactId>
			<scope>provided</scope>
		</dependency>
		<!-- The command line only; shaded into overlap-lens.jar, never needed by the Fiji plugin. -->
		<dependency>
			<groupId>info.picocli</groupId>
			<artifactId>picocli</artifactId>
			<optional>true</optional>
		</dependency>

		<dependency>
			<groupId>org.junit.jupiter</groupId>
			<artifactId>junit-jupiter-api</artifactId>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.junit.jupiter</groupId>
			<artifactId>junit-jupiter-params</artifactId>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.junit.jupiter</groupId>
			<artifactId>junit-jupiter-engine</artifactId>
			<scope>test</scope>
		</dependency>
		<dependency>
			<!-- jazzer-junit brings an older launcher; keep the platform on one version -->
			<groupId>org.junit.platform</groupId>
			<artifactId>junit-platform-launcher</artifactId>
			<version>1.13.4</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>com.code-intelligence</groupId>
			<artifactId>jazzer-junit</artifactId>
			<version>${jazzer.version}</version>
			<scope>test</scope>
		</dependency>
		<!-- ImageJMacroTest's child JVM: the Maven Central part of ImageJ2's legacy layer (the shared ImageJ2 legacy folder's
		     README lists it); the layer's own jars are not on Central and never on any classpath of this build.
		     imglib2 also serves the real TrakEM2 tests (trakem2real) below. -->
		<dependency>
			<groupId>net.imglib2</groupId>
			<artifactId>imglib2</artifactId>
			<version>7.1.4</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.javassist</groupId>
			<artifactId>javassist</artifactId>
			<version>3.29.2-GA</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>io.github.classgraph</groupId>
			<artifactId>classgraph</artifactId>
			<version>4.8.162</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>net.sf.trove4j</groupId>
			<artifactId>trove4j</artifactId>
			<version>3.0.3</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.boofcv</groupId>
			<artifactId>boofcv-feature</artifactId>
			<version>${boofcv.version}</version>
			<scope>test</scope>
		</dependency>
		<!-- Real TrakEM2 in a child JVM (trakem2real): the rest of the classpath of the shared TrakEM2 jars, from Maven
		     Central, as its README lists it. Never on the plugin's compile classpath; RealTrakEM2 picks them out of
		     the test classpath for the child JVM. -->
		<dependency>
			<groupId>org.apache.groovy</groupId>
			<artifactId>groovy</artifactId>
			<version>4.0.24</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.apache.groovy</groupId>
			<artifactId>groovy-json</artifactId>
			<version>4.0.24</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>gov.nist.math</groupId>
			<artifactId>jama</artifactId>
			<version>1.0.3</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>commons-codec</groupId>
			<artifactId>commons-codec</artifactId>
			<version>1.15</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.ejml</groupId>
			<artifactId>ejml-core</artifactId>
			<version>0.43.1</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.ejml</groupId>
			<artifactId>ejml-ddense</artifactId>
			<version>0.43.1</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.slf4j</groupId>
			<artifactId>slf4j-api</artifactId>
			<version>1.7.36</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.jfree</groupId>
			<artifactId>jfreechart</artifactId>
			<version>1.5.3</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.jogamp.java3d</groupId>
			<artifactId>vecmath</artifactId>
			<version>1.7.2</version>
			<scope>test</scope>
		</dependency>
		<dependency>
			<groupId>org.jogamp.java3d</groupId>
			<artifactId>java3d-core</artifactId>
			<version>1.7.2</version>
			<scope>test</scope>
		</dependency>
	</dependencies>

	<build>
		<resources>
			<!-- util.Software: version and git commit filtered into one resource, every other resource copied as is -->
			<resource>
				<directory>src/main/resources</directory>
				<filtering>true</filtering>
				<includes>
					<include>org/overlaplens/util/software.properties</include>
				</includes>
			</resource>
			<resource>
				<directory>src/main/resources</directory>
				<filtering>false</filtering>
				<excludes>
					<exclude>org/overlaplens/util/software.properties</exclude>
				</excludes>
			</resource>
		</resources>
		<plugins>
			<plugin>
				<artifactId>maven-surefire-plugin</artifactId>
				<configuration>
					<!-- the Fiji commands remember dialog values in java.util.prefs: keep the tests out of the user's -->
					<argLine>-Xmx3g -Djava.awt.headless=true -Djava.util.prefs.userRoot=${project.build.directory}/java-prefs</argLine>
					<trimStackTrace>true</trimStackTrace>
				</configuration>
			</plugin>
			<plugin>
				<artifactId>maven-assembly-plugin</artifactId>
				<executions>
					<execution>
						<id>cli-jar</id>
						<phase>package</phase>
						<goals>
							<goal>single</goal>
						</goals>
						<configuration>
							<finalName>overlap-lens</finalName>
							<appendAssemblyId>false</appendAssemblyId>
							<attach>false</attach>
							<descriptors>
								<descriptor>src/assembly/cli.xml</descriptor>
							</descriptors>
							<archive>
								<manifest>
									<mainClass>org.overlaplens.cli.Main</mainClass>
								</manifest>
							</archive>
						</configuration>
					</execution>
					<execution>
						<!-- target/fiji/: jars/Overlap_Lens-<version>.jar and scripts/Plugins/Overlap_Lens/*, to copy into Fiji.app -->
						<id>fiji-layout</id>
						<phase>package</phase>
						<goals>
							<goal>single</goal>
						</goals>
						<configuration>
							<finalName>fiji</finalName>
							<appendAssemblyId>false</appendAssemblyId>
							<attach>false</attach>
							<descriptors>
								<descriptor>src/assembly/fiji.xml</descriptor>
							</descriptors>
						</configuration>
					</execution>
				</executions>
			</plugin>
		</plugins>
	</build>
</project>
