<assembly xmlns="http://maven.apache.org/ASSEMBLY/2.1.0"
	xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
	xsi:schemaLocation="http://maven.apache.org/ASSEMBLY/2.1.0 https://maven.apache.org/xsd/assembly-2.1.0.xsd">
	<!-- target/fiji/ laid out as Fiji.app (and as an update site): the lean plugin jar in jars/, the macro and the
	     TrakEM2 scripts in scripts/Plugins/Overlap_Lens/ (Fiji lists them under Plugins > Overlap Lens). Installing is
	     copying target/fiji/* into Fiji.app. Everything else the plugin needs ships with Fiji. -->
	<id>fiji</id>
	<formats>
		<format>dir</format>
	</formats>
	<includeBaseDirectory>false</includeBaseDirectory>
	<dependencySets>
		<dependencySet>
			<outputDirectory>jars</outputDirectory>
			<useProjectArtifact>true</useProjectArtifact>
			<useTransitiveDependencies>false</useTransitiveDependencies>
			<outputFileNameMapping>${artifact.artifactId}-${artifact.version}.${artifact.extension}</outputFileNameMapping>
			<includes>
				<include>org.overlaplens:Overlap_Lens</include>
			</includes>
		</dependencySet>
	</dependencySets>
	<files>
		<file>
			<source>scripts/apply_result_in_trakem2.groovy</source>
			<outputDirectory>scripts/Plugins/Overlap_Lens</outputDirectory>
			<destName>Apply_Result_to_Front_TrakEM2_Project.groovy</destName>
		</file>
		<file>
			<source>scripts/estimate_in_trakem2.groovy</source>
			<outputDirectory>scripts/Plugins/Overlap_Lens</outputDirectory>
			<destName>Estimate_and_Apply_in_Front_TrakEM2_Project.groovy</destName>
		</file>
		<file>
			<source>scripts/estimate.ijm</source>
			<outputDirectory>scripts/Plugins/Overlap_Lens</outputDirectory>
			<destName>Estimate_Lens_Distortion_Macro.ijm</destName>
		</file>
	</files>
</assembly>
