/* mpi_link_none.c — the transport of a vehsim built without MPI: one
 * process, rank 0 of 1 (see mpi_link.h). Sending has nowhere to go. */
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "mpi_link.h"

static char host[256];

/* Started as one of several copies by mpirun or srun: refused, since every
 * copy would run the whole study on its own (and all but one would find the
 * output directory locked). */
int vs_mpi_start(int *argc, char ***argv, char *why, size_t why_size)
{
    (void)argc;
    (void)argv;
    static const char *vars[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"};
    for (size_t i = 0; i < sizeof vars / sizeof *vars; i++) {
        const char *n = getenv(vars[i]);
        if (n && atoi(n) > 1) {
            snprintf(why, why_size,
                     "this vehsim is built without MPI, but %s = %s copies of it were started: "
                     "each would run the whole study alone; build it with MPI (apt-get install "
                     "libopenmpi-dev, cmake -DVEHSIM_MPI=ON) or run one process",
                     vars[i], n);
            return -1;
        }
    }
    return 0;
}

int vs_mpi_rank(void)
{
    return 0;
}

int vs_mpi_size(void)
{
    return 1;
}

int vs_mpi_available(void)
{
    return 0;
}

int vs_mpi_thread_level(void)
{
    return 0;
}

const char *vs_mpi_host(void)
{
    if (!host[0] && gethostname(host, sizeof host - 1) != 0)
        snprintf(host, sizeof host, "localhost");
    return host;
}

int vs_mpi_send(int dest, int tag, const char *bytes, size_t len, char *why, size_t why_size)
{
    (void)tag;
    (void)bytes;
    (void)len;
    snprintf(why, why_size, "no rank %d: vehsim runs as one process (built without MPI)", dest);
    return -1;
}

int vs_mpi_recv(int source, double timeout, int *from, int *tag, char **bytes, size_t *len,
                char *why, size_t why_size)
{
    (void)source;
    (void)timeout;
    (void)from;
    (void)tag;
    (void)bytes;
    (void)len;
    snprintf(why, why_size, "no other rank: vehsim runs as one process (built without MPI)");
    return -1;
}

const char *vs_mpi_said_bye(int r)
{
    (void)r;
    return NULL;
}

int vs_mpi_finish(const char *message, int status)
{
    (void)message;
    return status;
}

void vs_mpi_set_quiet(int quiet)
{
    (void)quiet;
}

void vs_mpi_abort(int code)
{
    exit(code);
}
