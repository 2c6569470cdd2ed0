<assembly xmlns="http://maven.apache.org/ASSEMBLY/2.1.0"
	xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
	xsi:schemaLocation="http://maven.apache.org/ASSEMBLY/2.1.0 https://maven.apache.org/xsd/assembly-2.1.0.xsd">
	<!-- The runnable command line: our classes, picocli, and the Fiji libraries the plugin jar leaves to Fiji (ij,
	     commons-math3, gson; provided scope, which the shade plugin cannot include). scijava-common is not needed
	     by the CLI. -->
	<id>cli</id>
	<formats>
		<format>jar</format>
	</formats>
	<includeBaseDirectory>false</includeBaseDirectory>
	<dependencySets>
		<dependencySet>
			<outputDirectory>/</outputDirectory>
			<useProjectArtifact>true</useProjectArtifact>
			<unpack>true</unpack>
			<scope>runtime</scope>
			<includes>
				<include>org.overlaplens:Overlap_Lens</include>
				<include>info.picocli:picocli</include>
			</includes>
			<unpackOptions>
				<excludes>
					<exclude>META-INF/MANIFEST.MF</exclude>
					<exclude>META-INF/maven/**</exclude>
				</excludes>
			</unpackOptions>
		</dependencySet>
		<dependencySet>
			<outputDirectory>/</outputDirectory>
			<useProjectArtifact>false</useProjectArtifact>
			<unpack>true</unpack>
			<scope>provided</scope>
			<includes>
				<include>net.imagej:ij</include>
				<include>org.apache.commons:commons-math3</include>
				<include>com.google.code.gson:gson</include>
			</includes>
			<unpackOptions>
				<excludes>
					<exclude>META-INF/MANIFEST.MF</exclude>
					<!-- gson's Java 9 module descriptor: the runnable jar is no module (and not multi-release) -->
					<exclude>META-INF/versions/**</exclude>
					<exclude>META-INF/*.SF</exclude>
					<exclude>META-INF/*.DSA</exclude>
					<exclude>META-INF/*.RSA</exclude>
					<exclude>META-INF/maven/**</exclude>
				</excludes>
			</unpackOptions>
		</dependencySet>
	</dependencySets>
</assembly>
