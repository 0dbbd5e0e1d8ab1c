/* A full disk, injected where a test may not mount a small file system: preloaded
 * (LD_PRELOAD), this library makes write() and pwrite() into files under the folder
 * RBC_FULL_DISK_FOLDER fail with ENOSPC once RBC_FULL_DISK_BYTES bytes have been written there by
 * the process, as a disk of that size would. Other files are written as usual. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

static long long written_under_folder = 0;

/* Whether `fd` is a file under the folder. */
static int under_folder(int fd) {
  const char* folder = getenv("RBC_FULL_DISK_FOLDER");
  if (!folder || !*folder) return 0;
  char link[64], path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  if (n <= 0) return 0;
  path[n] = '\0';
  const size_t length = strlen(folder);
  return strncmp(path, folder, length) == 0 && (path[length] == '/' || path[length] == '\0');
}

/* How many of `count` bytes the disk still takes (0: it is full). */
static size_t room(int fd, size_t count) {
  if (!under_folder(fd)) return count;
  const char* limit = getenv("RBC_FULL_DISK_BYTES");
  const long long capacity = limit ? atoll(limit) : 0;
  const long long left = capacity - written_under_folder;
  return left <= 0 ? 0 : (long long)count < left ? count : (size_t)left;
}

ssize_t write(int fd, const void* data, size_t count) {
  static ssize_t (*system_write)(int, const void*, size_t) = NULL;
  if (!system_write) system_write = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  const size_t allowed = room(fd, count);
  if (count > 0 && allowed == 0) {
    errno = ENOSPC;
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
    errno = ENOSPC;
    return -1;
  }
  const ssize_t n = system_pwrite(fd, data, allowed, offset);
  if (n > 0 && under_folder(fd)) written_under_folder += n;
  return n;
}

ssize_t pwrite64(int fd, const void* data, size_t count, off_t offset) { return pwrite(fd, data, count, offset); }
