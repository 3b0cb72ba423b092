/* l_lock.c — core.lock: one study per output directory at a time.
 *
 *   core.lock.acquire(path) -> lock | nil, message, holder pid (or nil)
 *   lock:release()              (also on garbage collection and as a <close> variable)
 *
 * An exclusive, non-blocking flock(2) on `path` (DIR/.lock), held while the
 * study runs. flock belongs to the open file, so a second study in the same
 * process or another process is refused alike, and the kernel drops the lock
 * when the process ends however it ends (SIGKILL included): a stale .lock file
 * never blocks anyone. The holder writes its pid into the file for the
 * refusal's message. */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <unistd.h>

#include "vs_lua.h"

#define VS_LOCK_MT "vehsim.lock"

typedef struct {
    int fd; /* -1 once released */
} dir_lock;

static void release(dir_lock *l)
{
    if (l->fd >= 0) {
        flock(l->fd, LOCK_UN);
        close(l->fd);
        l->fd = -1;
    }
}

/* The pid the holder wrote, or 0. */
static long holder_pid(int fd)
{
    char buf[32] = {0};
    ssize_t got = pread(fd, buf, sizeof buf - 1, 0);
    return got > 0 ? strtol(buf, NULL, 10) : 0;
}

static int l_acquire(lua_State *L)
{
    const char *path = vs_lua_check_string(L, 1);
    dir_lock *l = lua_newuserdatauv(L, sizeof *l, 0);
    l->fd = -1;
    luaL_setmetatable(L, VS_LOCK_MT);
    int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
        lua_pushnil(L);
        lua_pushfstring(L, "cannot create the lock file '%s': %s", path, strerror(errno));
        return 2;
    }
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        int busy = errno == EWOULDBLOCK;
        int e = errno;
        long pid = busy ? holder_pid(fd) : 0;
        close(fd);
        lua_pushnil(L);
        if (busy)
            lua_pushfstring(L, "'%s' is held by another study", path);
        else
            lua_pushfstring(L, "cannot lock '%s': %s", path, strerror(e));
        if (pid > 0)
            lua_pushinteger(L, pid);
        else
            lua_pushnil(L);
        return 3;
    }
    l->fd = fd;
    char pid[32];
    int n = snprintf(pid, sizeof pid, "%ld\n", (long)getpid());
    if (ftruncate(fd, 0) != 0 || pwrite(fd, pid, (size_t)n, 0) != n) {
        /* the pid is for messages only: a lock that cannot record it still holds */
    }
    return 1;
}

static int l_release(lua_State *L)
{
    release(luaL_checkudata(L, 1, VS_LOCK_MT));
    return 0;
}

int vs_lua_open_lock(lua_State *L)
{
    static const luaL_Reg methods[] = {{"release", l_release}, {NULL, NULL}};
    static const luaL_Reg meta[] = {{"__gc", l_release}, {"__close", l_release}, {NULL, NULL}};
    vs_lua_new_type(L, VS_LOCK_MT, methods, meta);
    static const luaL_Reg fns[] = {{"acquire", l_acquire}, {NULL, NULL}};
    luaL_newlib(L, fns);
    return 1;
}
