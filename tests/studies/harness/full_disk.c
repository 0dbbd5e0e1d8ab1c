/* A file system that refuses writes, injected where a test may not mount a small one (or cannot
 * make the fault at all: root passes every permission): preloaded (LD_PRELOAD), this library
 * counts the bytes a process writes into files under the folder RBC_FULL_DISK_FOLDER and, once
 * RBC_FULL_DISK_BYTES have been written there, refuses as RBC_FULL_DISK_ERROR says:
 *   ENOSPC (the default) a full disk, EDQUOT a quota, EIO an I/O error: write() and pwrite() fail;
 *   EACCES a permission withdrawn: the writes pass, and then open() of a file for writing fails.
 * Other files are written as usual. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

static long long written_under_folder = 0;

static int injected_error(void) {
  const char* name = getenv("RBC_FULL_DISK_ERROR");
  if (!name || !*name || strcmp(name, "ENOSPC") == 0) return ENOSPC;
  if (strcmp(name, "EDQUOT") == 0) return EDQUOT;
  if (strcmp(name, "EIO") == 0) return EIO;
  if (strcmp(name, "EACCES") == 0) return EACCES;
  return ENOSPC;
}

static int path_under_folder(const char* path) {
  const char* folder = getenv("RBC_FULL_DISK_FOLDER");
  if (!folder || !*folder || !path) return 0;
  const size_t length = strlen(folder);
  return strncmp(path, folder, length) == 0 && (path[length] == '/' || path[length] == '\0');
}

/* Whether `fd` is a file under the folder. */
static int under_folder(int fd) {
  if (!getenv("RBC_FULL_DISK_FOLDER")) return 0;
  char link[64], path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return 0;
  path[n] = '\0';
  return path_under_folder(path);
}

static long long capacity(void) {
  const char* limit = getenv("RBC_FULL_DISK_BYTES");
  return limit ? atoll(limit) : 0;
}

/* How many of `count` bytes the file system still takes (0: none). */
static size_t room(int fd, size_t count) {
  if (injected_error() == EACCES || !under_folder(fd)) return count;
  const long long left = capacity() - written_under_folder;
  return left <= 0 ? 0 : (long long)count < left ? count : (size_t)left;
}

ssize_t write(int fd, const void* data, size_t count) {
  static ssize_t (*system_write)(int, const void*, size_t) = NULL;
  if (!system_write) system_write = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  const size_t allowed = room(fd, count);
  if (count > 0 && allowed == 0) {
    errno = injected_error();
    return -1;
  }
  const ssize_t n = system_write(fd, data, allowed);
  if (n > 0 && under_folder(fd)) written_under_folder += n;
  return n;
}

ssize_t pwrite(int fd, const void* data, size_t count, off_t offset) {
  static ssize_t (*system_pwrite)(int, const void*, size_t, off_t) = NULL;
  if (!system_pwrite) system_pwrite = (ssize_t(*)(int, const void*, size_t, off_t))dlsym(RTLD_NEXT, "pwrite");
  const size_t allowed = room(fd, count);
  if (count > 0 && allowed == 0) {
    errno = injected_error();
    return -1;
  }
  const ssize_t n = system_pwrite(fd, data, allowed, offset);
  if (n > 0 && under_folder(fd)) written_under_folder += n;
  return n;
}

ssize_t pwrite64(int fd, const void* data, size_t count, off_t offset) { return pwrite(fd, data, count, offset); }

/* A permission withdrawn: past the budget, no file under the folder opens for writing. */
static int open_refused(const char* path, int flags) {
  return injected_error() == EACCES && (flags & (O_WRONLY | O_RDWR)) && path_under_folder(path) &&
         written_under_folder >= capacity();
}

int open(const char* path, int flags, ...) {
  static int (*system_open)(const char*, int, ...) = NULL;
  if (!system_open) system_open = (int (*)(const char*, int, ...))dlsym(RTLD_NEXT, "open");
  mode_t mode = 0;
  if (flags & (O_CREAT | O_TMPFILE)) {
    va_list arguments;
    va_start(arguments, flags);
    mode = (mode_t)va_arg(arguments, int);
    va_end(arguments);
  }
  if (open_refused(path, flags)) {
    errno = EACCES;
    return -1;
  }
  return system_open(path, flags, mode);
}

int open64(const char* path, int flags, ...) {
  mode_t mode = 0;
  if (flags & (O_CREAT | O_TMPFILE)) {
    va_list arguments;
    va_start(arguments, flags);
    mode = (mode_t)va_arg(arguments, int);
    va_end(arguments);
  }
  return open(path, flags, mode);
}
