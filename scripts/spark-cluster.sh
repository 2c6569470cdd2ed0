#!/usr/bin/env bash
# Sourced by spark-standalone-check.sh and bench-spark.sh: a Spark standalone cluster on this machine, a
# Master and Workers as separate JVMs started from the job's own jar, as README's "Spark" section describes.
#   start_spark_cluster DIR WORKERS CORES MEMORY   sets SPARK_MASTER_URL, MASTER_PID, WORKER_PIDS
#   stop_spark_cluster                              ends exactly those JVMs (by their ids)
# Needs SPARK_JAR (spark/target/overlap-lens-spark.jar).

# Java 17: the JDK internals Spark reflects into (the list of spark/pom.xml's spark.addOpens); java -jar reads
# them from the jar's manifest, java -cp needs them on the command line.
SPARK_OPENS=()
for p in java.lang java.lang.invoke java.lang.reflect java.io java.net java.nio java.util java.util.concurrent \
	java.util.concurrent.atomic jdk.internal.ref sun.nio.ch sun.nio.cs sun.security.action sun.util.calendar; do
	SPARK_OPENS+=("--add-opens=java.base/$p=ALL-UNNAMED")
done

free_port() {
	python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

start_spark_cluster() {
	local dir=$1 workers=$2 cores=$3 memory=$4
	mkdir -p "$dir/spark-home/jars"
	# the workers launch executors through Spark's launcher: it wants SPARK_HOME/jars (here: the job jar,
	# which holds Spark) and the Scala version, else "Cannot find any build directories"
	ln -sf "$(realpath "$SPARK_JAR")" "$dir/spark-home/jars/overlap-lens-spark.jar"
	export SPARK_HOME="$dir/spark-home" SPARK_SCALA_VERSION=2.12
	local port ui
	port=$(free_port)
	ui=$(free_port)
	java -Xmx512m "${SPARK_OPENS[@]}" -cp "$SPARK_JAR" org.apache.spark.deploy.master.Master \
		--host 127.0.0.1 --port "$port" --webui-port "$ui" >"$dir/master.log" 2>&1 &
	MASTER_PID=$!
	SPARK_MASTER_URL="spark://127.0.0.1:$port"
	SPARK_MASTER_UI="http://127.0.0.1:$ui"
	WORKER_PIDS=()
	local i
	for ((i = 1; i <= workers; i++)); do
		java -Xmx512m "${SPARK_OPENS[@]}" -cp "$SPARK_JAR" org.apache.spark.deploy.worker.Worker \
			--host 127.0.0.1 --cores "$cores" --memory "$memory" --work-dir "$dir/worker-$i" --webui-port 0 \
			"$SPARK_MASTER_URL" >"$dir/worker-$i.log" 2>&1 &
		WORKER_PIDS+=($!)
	done
	# the master's status page says when all workers have registered
	local t
	for ((t = 0; t < 240; t++)); do
		if curl -fs "$SPARK_MASTER_UI/json/" 2>/dev/null | grep -q "\"aliveworkers\" : $workers"; then
			echo "cluster: $SPARK_MASTER_URL, $workers workers x $cores core(s), $memory each (logs in $dir)"
			return 0
		fi
		sleep 0.5
	done
	echo "the standalone cluster did not come up in 120 s; see $dir/master.log and $dir/worker-*.log" >&2
	return 1
}

# The executor JVMs worker N launched (its children)
executors_of_worker() {
	ps -o pid=,args= --ppid "${WORKER_PIDS[$(($1 - 1))]}" | awk '/CoarseGrainedExecutorBackend/ {print $1}'
}

stop_spark_cluster() {
	local p
	for p in "${WORKER_PIDS[@]}" "${MASTER_PID:-}"; do
		[ -n "$p" ] && kill "$p" 2>/dev/null || true
	done
	for p in "${WORKER_PIDS[@]}" "${MASTER_PID:-}"; do
		[ -n "$p" ] && wait "$p" 2>/dev/null || true
	done
}
