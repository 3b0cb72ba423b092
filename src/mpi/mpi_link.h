/* mpi_link.h — the message transport between the ranks of an MPI job
 * (issue 16), and nothing else: no Lua, no numerics. Two implementations of
 * one interface: mpi_link.c (built with -DVEHSIM_MPI=ON|AUTO when FindMPI
 * finds MPI) and mpi_link_none.c (one process: rank 0 of 1). Only the vehsim
 * executable links it (src/main.c starts and ends MPI, src/mpi/l_mpi.c gives
 * it to Lua); the libraries and the stock-Lua module vehsim.so never do.
 *
 * Messages are byte strings with a tag. Only the main thread calls into MPI:
 * the worker pool's threads simulate and never communicate, so the thread
 * level asked for is MPI_THREAD_FUNNELED. */
#ifndef VS_MPI_LINK_H
#define VS_MPI_LINK_H

#include <stddef.h>

/* Tags of the protocol (lua/vehsim/distribute.lua speaks it; BYE is the
 * transport's own: a rank's script has ended, with its error text or ""). */
enum { VS_MPI_TAG_BYE = 9 };

/* Start MPI (MPI_Init_thread, MPI_THREAD_FUNNELED) when the process was
 * started by mpirun/srun, or when VEHSIM_MPI=1; otherwise stay one process.
 * Returns 0, or -1 with a message in why (MPI could not start). */
int vs_mpi_start(int *argc, char ***argv, char *why, size_t why_size);
int vs_mpi_rank(void);
int vs_mpi_size(void);
const char *vs_mpi_host(void);        /* MPI_Get_processor_name, or gethostname */
int vs_mpi_available(void);           /* built with MPI */
int vs_mpi_thread_level(void);        /* the level MPI granted (0 without MPI) */

/* Send len bytes to rank dest with tag (blocking, standard mode).
 * 0, or -1 with why. */
int vs_mpi_send(int dest, int tag, const char *bytes, size_t len, char *why, size_t why_size);

/* Wait for the next message from `source` (-1: any rank), polling with a
 * short sleep so that a waiting rank leaves its core to the simulations.
 * timeout < 0: wait for ever. Returns 1 and the message (*bytes malloc'd,
 * the caller frees it), 0 on timeout, -1 with why on failure, -2 when the
 * core's stop request (interrupt.h: Ctrl-C, SIGTERM) came while waiting. A BYE from a
 * rank is noted (vs_mpi_said_bye) before it is returned. */
int vs_mpi_recv(int source, double timeout, int *from, int *tag, char **bytes, size_t *len,
                char *why, size_t why_size);

/* Whether rank r has said BYE, and its text (NULL until it has). */
const char *vs_mpi_said_bye(int r);

/* The end of the script on this rank: message is NULL when the script ran
 * through, else its error. A worker sends BYE to rank 0; rank 0 tells the
 * ranks still in a study to stop, collects every BYE and prints the error of
 * a rank that differs from its own (quiet = its own error was a copy of
 * rank 0's, said there). Then MPI_Finalize. Returns the exit status to use. */
int vs_mpi_finish(const char *message, int status);

/* Mark this rank's error as a copy of one rank 0 reports (nothing to print). */
void vs_mpi_set_quiet(int quiet);

/* End every rank at once (MPI_Abort): for a rank that cannot go on. */
void vs_mpi_abort(int code);

#endif
