package org.overlaplens.spark;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.apache.spark.SparkConf;
import org.apache.spark.api.java.JavaSparkContext;
import org.overlaplens.OverlapLensException;
import org.overlaplens.cli.EstimateCommand;
import org.overlaplens.pipeline.AllLayersEstimate;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.Progress;

import picocli.CommandLine;

/**
 * The Spark job's command line: {@code [--master URL] [--app-name NAME] estimate PROJECT.xml --out DIR
 * [--all-layers] [estimate's options]}. Under spark-submit the master comes from spark-submit; run directly
 * ({@code java -jar}) it defaults to local[*], and Spark's settings come as {@code -Dspark.*} (SparkConf reads
 * them). On a cluster the job ships its own jar ({@link SparkCluster}); estimate's options are parsed by the
 * single-machine command.
 */
public final class SparkMain {

	static final String USAGE = "usage: overlap-lens-spark [--master URL] [--app-name NAME] estimate PROJECT.xml " +
		"--out DIR [--all-layers] [estimate options, see: estimate --help]; Spark settings as -Dspark.* before -jar " +
		"(-Dspark.executor.memory=1g, -Dspark.overlaplens.executorTimeout=120 s, -Dspark.overlaplens.layersInFlight=N)";

	private SparkMain() {}

	public static void main(final String[] args) {
		System.exit(run(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true)));
	}

	/** Runs the job and returns its exit status (tests call this). */
	public static int run(final String[] args, final PrintWriter out, final PrintWriter err) {
		final boolean debug = Arrays.asList(args).contains("--debug");
		String master = null, appName = "overlap-lens estimate";
		int i = 0;
		for (; i < args.length && args[i].startsWith("--"); i++) {
			if (args[i].equals("--master") && i + 1 < args.length) master = args[++i];
			else if (args[i].equals("--app-name") && i + 1 < args.length) appName = args[++i];
			else if (args[i].equals("--help") || args[i].equals("-h")) {
				out.println(USAGE);
				return 0;
			}
			else {
				err.println("overlap-lens-spark: unknown option " + args[i] + " (" + USAGE + ")");
				return 2;
			}
		}
		if (i >= args.length || !args[i].equals("estimate")) {
			err.println("overlap-lens-spark: expected the subcommand estimate (" + USAGE + ")");
			return 2;
		}
		final List<String> rest = new ArrayList<>(Arrays.asList(args).subList(i + 1, args.length));
		final CommandLine cl = new CommandLine(new EstimateCommand());
		final EstimateOptions o;
		try {
			final CommandLine.ParseResult pr = cl.parseArgs(rest.toArray(new String[0]));
			if (pr.isUsageHelpRequested()) {
				cl.usage(out);
				return 0;
			}
			o = ((EstimateCommand) cl.getCommand()).options();
		}
		catch (final CommandLine.ParameterException e) {
			err.println("overlap-lens-spark estimate: " + e.getMessage().replace('\n', ' ') + " (see: estimate --help)");
			return 2;
		}
		catch (final OverlapLensException e) {
			err.println("overlap-lens-spark estimate: " + e.getMessage());
			return 1;
		}
		o.commandLine = new ArrayList<>(Arrays.asList("spark-submit", "overlap-lens-spark.jar"));
		o.commandLine.addAll(Arrays.asList(args));

		final SparkConf conf = new SparkConf().setAppName(appName);
		if (master != null) conf.setMaster(master);
		else if (!conf.contains("spark.master")) conf.setMaster("local[*]");
		if (SparkCluster.inProcess(conf.get("spark.master"))) conf.setIfMissing("spark.ui.enabled", "false");
		SparkCluster.shipThisJob(conf);
		SparkCluster.retryElsewhere(conf);
		ExecutorLog.register(conf);
		JavaSparkContext context = null;
		final java.util.Map<String, org.apache.logging.log4j.Level> levels = new java.util.LinkedHashMap<>();
		try (JavaSparkContext sc = new JavaSparkContext(conf)) {
			context = sc;
			sc.setLogLevel("WARN");
			if (!debug && SparkCluster.inProcess(sc.master())) quietTaskFailures(levels);
			if (!SparkCluster.inProcess(sc.master())) ImageSeenNowhere.watch(sc.sc());
			SparkCluster.awaitExecutors(sc);
			final Progress progress = Progress.console(out);
			if (o.allLayers) {
				final AllLayersEstimate.Result p = SparkEstimate.runAllLayers(sc, o, progress);
				out.println("layers: " + p.layers.size() + ", pooled model: " + p.resultFile.toAbsolutePath());
				out.println(p.verdictSummary());
			}
			else {
				final EstimateResult r = SparkEstimate.run(sc, o, progress);
				out.println("report: " + r.report().toAbsolutePath());
			}
			return 0;
		}
		catch (final Exception | Error e) {
			// Spark's own exceptions are checked ones thrown unchecked from Scala
			if (debug) e.printStackTrace(err);
			final String m = message(e);
			err.println("overlap-lens-spark estimate: " + (isOurs(e) ? m : SparkCluster.explain(m, context)));
			return 1;
		}
		finally {
			org.apache.logging.log4j.core.config.Configurator.setLevel(levels);
			out.flush();
			err.flush();
		}
	}

	/** Spark's loggers that report each failed or killed task, with its stack trace. */
	private static final String[] TASK_FAILURE_LOGGERS = { "org.apache.spark.executor.Executor",
		"org.apache.spark.scheduler.TaskSetManager", "org.apache.spark.storage.BlockManager" };

	/**
	 * In process (local[N]) the executor is this JVM: its report of a failed task (a stack trace for the task, the
	 * scheduler's "Lost task" with the same trace for it and for each task the failure killed) repeats what the
	 * job's one line says (the executor's message, naming the file); only errors that end the job stay (the
	 * scheduler's "aborting job"). --debug keeps them all, and a cluster's executors log to their own stderr.
	 *
	 * @param previous receives each logger's level before, for the caller to restore
	 */
	static void quietTaskFailures(final java.util.Map<String, org.apache.logging.log4j.Level> previous) {
		final org.apache.logging.log4j.core.LoggerContext ctx = (org.apache.logging.log4j.core.LoggerContext)
			org.apache.logging.log4j.LogManager.getContext(false);
		final java.util.Map<String, org.apache.logging.log4j.Level> quiet = new java.util.LinkedHashMap<>();
		for (final String name : TASK_FAILURE_LOGGERS) {
			previous.put(name, ctx.getConfiguration().getLoggerConfig(name).getLevel());
			quiet.put(name, name.endsWith(".Executor") ? org.apache.logging.log4j.Level.FATAL
				: org.apache.logging.log4j.Level.ERROR);
		}
		org.apache.logging.log4j.core.config.Configurator.setLevel(quiet);
	}

	private static boolean isOurs(final Throwable e) {
		for (Throwable t = e; t != null; t = t.getCause())
			if (t instanceof OverlapLensException) return true;
		return false;
	}

	/** The OverlapLensException an executor threw (Spark wraps it), else the error itself, on one line. */
	static String message(final Throwable e) {
		for (Throwable t = e; t != null; t = t.getCause())
			if (t instanceof OverlapLensException) return t.getMessage();
		final String m = e.getMessage();
		final String line = m == null ? e.toString() : m.split("\n")[0];
		return line.length() > 400 ? line.substring(0, 400) + "..." : line;
	}
}
