/* mpi_link.c — the message transport over MPI (see mpi_link.h). Built only
 * when CMake found MPI (VEHSIM_MPI=ON|AUTO). */
#define _POSIX_C_SOURCE 200809L
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "interrupt.h" /* src/core: the stop request of Ctrl-C and SIGTERM */
#include "mpi_link.h"

static int started;      /* MPI_Init_thread was called here */
static int rank, size = 1;
static int level;        /* the thread level granted */
static int quiet;        /* this rank's error is a copy of rank 0's */
static char host[MPI_MAX_PROCESSOR_NAME + 1];
static char **bye;       /* bye[r]: rank r's closing text, once said */

/* Started by a launcher: Open MPI's mpirun, PMIx/PMI (srun, MPICH's hydra).
 * A plain `vehsim study.lua` stays one process and never touches MPI (a
 * singleton MPI_Init costs time and, under LeakSanitizer, Open MPI's leaks). */
static int launched(void)
{
    static const char *vars[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"};
    const char *force = getenv("VEHSIM_MPI");
    if (force && *force)
        return strcmp(force, "0") != 0;
    for (size_t i = 0; i < sizeof vars / sizeof *vars; i++)
        if (getenv(vars[i]))
            return 1;
    return 0;
}

static void error_text(int code, char *why, size_t why_size)
{
    char text[MPI_MAX_ERROR_STRING];
    int n = 0;
    if (MPI_Error_string(code, text, &n) != MPI_SUCCESS)
        snprintf(text, sizeof text, "MPI error %d", code);
    snprintf(why, why_size, "%s", text);
}

/* The worker ranks' stdout and stderr go to /dev/null: the script runs on
 * every rank and would print everything N times; only rank 0 speaks.
 * VEHSIM_MPI_QUIET=0 keeps them (debugging). A failing rank's error reaches
 * rank 0 in its BYE and is printed there (vs_mpi_finish). */
static void silence_workers(void)
{
    const char *keep = getenv("VEHSIM_MPI_QUIET");
    if (rank == 0 || (keep && strcmp(keep, "0") == 0))
        return;
    fflush(stdout);
    fflush(stderr);
    if (!freopen("/dev/null", "w", stdout) || !freopen("/dev/null", "w", stderr))
        return; /* the old streams stay: louder, not wrong */
}

/* A script that ends with os.exit() leaves main() without vs_mpi_finish:
 * the rank still says BYE and finalises, or Open MPI would end the job as
 * "exited without calling MPI_Finalize". */
static void finish_at_exit(void)
{
    if (started)
        vs_mpi_finish(NULL, 0);
}

int vs_mpi_start(int *argc, char ***argv, char *why, size_t why_size)
{
    if (!launched())
        return 0;
    int code = MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &level);
    if (code != MPI_SUCCESS) {
        error_text(code, why, why_size);
        return -1;
    }
    started = 1;
    /* errors come back as codes (a message on rank 0), not as an abort */
    MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    int n = 0;
    if (MPI_Get_processor_name(host, &n) != MPI_SUCCESS)
        host[0] = '\0';
    bye = calloc((size_t)size, sizeof *bye);
    if (!bye) {
        snprintf(why, why_size, "out of memory");
        return -1;
    }
    if (level < MPI_THREAD_FUNNELED) {
        snprintf(why, why_size, "MPI grants thread level %d, below MPI_THREAD_FUNNELED", level);
        return -1;
    }
    silence_workers();
    atexit(finish_at_exit);
    return 0;
}

int vs_mpi_rank(void)
{
    return rank;
}

int vs_mpi_size(void)
{
    return size;
}

int vs_mpi_available(void)
{
    return 1;
}

int vs_mpi_thread_level(void)
{
    return level;
}

const char *vs_mpi_host(void)
{
    if (!host[0] && gethostname(host, sizeof host - 1) != 0)
        snprintf(host, sizeof host, "localhost");
    return host;
}

static void nap(long ns)
{
    struct timespec t = {0, ns};
    nanosleep(&t, NULL);
}

int vs_mpi_send(int dest, int tag, const char *bytes, size_t len, char *why, size_t why_size)
{
    if (!started || dest < 0 || dest >= size || dest == rank) {
        snprintf(why, why_size, "no rank %d to send to (rank %d of %d)", dest, rank, size);
        return -1;
    }
    if (len > (size_t)0x7fffffff) {
        snprintf(why, why_size, "a message of %zu bytes is too long", len);
        return -1;
    }
    /* MPI_Send of a message beyond Open MPI's eager limit (4 kB on shared
     * memory; a run of vs.simulate_many is 0.7 MB) busy-waits until the
     * receiver takes it, which on a node with more ranks than cores takes a
     * core from the ranks still simulating. So: Isend, and test with naps,
     * as vs_mpi_recv waits (no gain could be measured on the loaded 2-core
     * development machine; docs/cluster.md). A small message is done at the
     * first test, as MPI_Send's was. */
    MPI_Request req;
    int code = MPI_Isend(bytes, (int)len, MPI_BYTE, dest, tag, MPI_COMM_WORLD, &req);
    long sleep_ns = 2000;
    for (int done = 0; code == MPI_SUCCESS && !done;) {
        for (int k = 0; k < 8 && !done && code == MPI_SUCCESS; k++)
            code = MPI_Test(&req, &done, MPI_STATUS_IGNORE);
        if (!done && code == MPI_SUCCESS) {
            nap(sleep_ns);
            if (sleep_ns < 1000000)
                sleep_ns *= 2;
        }
    }
    if (code != MPI_SUCCESS) {
        error_text(code, why, why_size);
        return -1;
    }
    return 0;
}

int vs_mpi_recv(int source, double timeout, int *from, int *tag, char **bytes, size_t *len,
                char *why, size_t why_size)
{
    if (!started || source >= size || source == rank) {
        snprintf(why, why_size, "no rank %d to wait for (rank %d of %d)", source, rank, size);
        return -1;
    }
    int src = source < 0 ? MPI_ANY_SOURCE : source;
    double t0 = MPI_Wtime();
    long sleep_ns = 2000; /* from 2 µs up to 1 ms: quick answers stay quick */
    MPI_Status st;
    for (;;) {
        int flag = 0;
        /* a few probes a wake-up: Open MPI moves a message of 0.5-4 kB (the
         * shared-memory FIFO, not the fast box) in several progress calls,
         * and with one probe a nap its answer took 3-6 ms instead of 0.3 */
        for (int k = 0; k < 8 && !flag; k++) {
            int code = MPI_Iprobe(src, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
            if (code != MPI_SUCCESS) {
                error_text(code, why, why_size);
                return -1;
            }
        }
        if (flag)
            break;
        if (vs_interrupt_pending()) { /* SIGTERM from mpirun (a rank died), or Ctrl-C */
            snprintf(why, why_size, "interrupted");
            return -2;
        }
        if (timeout >= 0 && MPI_Wtime() - t0 > timeout)
            return 0;
        nap(sleep_ns);
        if (sleep_ns < 1000000)
            sleep_ns *= 2;
    }
    int count = 0;
    MPI_Get_count(&st, MPI_BYTE, &count);
    char *buf = malloc((size_t)count + 1);
    if (!buf) {
        snprintf(why, why_size, "out of memory for a message of %d bytes", count);
        return -1;
    }
    int code = MPI_Recv(buf, count, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (code != MPI_SUCCESS) {
        free(buf);
        error_text(code, why, why_size);
        return -1;
    }
    buf[count] = '\0';
    if (st.MPI_TAG == VS_MPI_TAG_BYE && !bye[st.MPI_SOURCE])
        bye[st.MPI_SOURCE] = strdup(buf);
    *from = st.MPI_SOURCE;
    *tag = st.MPI_TAG;
    *bytes = buf;
    *len = (size_t)count;
    return 1;
}

const char *vs_mpi_said_bye(int r)
{
    return bye && r >= 0 && r < size ? bye[r] : NULL;
}

void vs_mpi_set_quiet(int q)
{
    quiet = q;
}

/* Rank 0's end: every rank still in a study is told to stop (a STOP of the
 * protocol, tag 8: lua/vehsim/distribute.lua), then every BYE is collected;
 * a worker's error that is not the one rank 0 printed is printed, naming the
 * rank. A message left unread (the STOP of a rank that had already ended) is
 * harmless at MPI_Finalize. */
static void collect_byes(const char *message)
{
    static const char stop[] = "return { kind = 'stop', message = 'rank 0 ended its script' }";
    for (int r = 1; r < size; r++)
        if (!bye[r])
            MPI_Send(stop, (int)sizeof stop - 1, MPI_BYTE, r, 8, MPI_COMM_WORLD);
    for (int r = 1; r < size; r++) {
        while (!bye[r]) {
            int from, tag;
            char *bytes;
            size_t len;
            char why[256];
            if (vs_mpi_recv(r, -1, &from, &tag, &bytes, &len, why, sizeof why) < 0) {
                fprintf(stderr, "vehsim: rank %d: %s\n", r, why);
                break;
            }
            free(bytes); /* late answers of an abandoned study, then the BYE */
        }
        if (bye[r] && bye[r][0] && !(message && strcmp(bye[r], message) == 0) && strcmp(bye[r], "quiet") != 0)
            fprintf(stderr, "vehsim: rank %d: %s\n", r, bye[r]);
    }
}

int vs_mpi_finish(const char *message, int status)
{
    if (!started)
        return status;
    if (rank == 0) {
        collect_byes(message);
    } else {
        const char *text = !message ? "" : quiet ? "quiet" : message;
        MPI_Send(text, (int)strlen(text), MPI_BYTE, 0, VS_MPI_TAG_BYE, MPI_COMM_WORLD);
    }
    MPI_Finalize();
    started = 0;
    for (int r = 0; r < size; r++)
        free(bye[r]);
    free(bye);
    bye = NULL;
    return status;
}

void vs_mpi_abort(int code)
{
    if (started)
        MPI_Abort(MPI_COMM_WORLD, code);
    exit(code);
}
