/* A preload library for tests/output_folder_test.cpp: records, in the order the program makes
 * them, every fsync (with the path its descriptor names) and every rename/renameat2 (with both
 * paths) into the file named by ROTOR_TEST_SYSCALL_LOG, then does the real call. It lets a test
 * check that the output folder is synced to disk before it is renamed into place. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static void record(const char* what, const char* a, const char* b) {
  const char* log = getenv("ROTOR_TEST_SYSCALL_LOG");
  if (!log) return;
  FILE* f = fopen(log, "a");
  if (!f) return;
  fprintf(f, "%s %s%s%s\n", what, a, b ? " " : "", b ? b : "");
  fclose(f);
}

int fsync(int fd) {
  char link[64], path[4096];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = readlink(link, path, sizeof path - 1);
  path[n > 0 ? n : 0] = '\0';
  record("fsync", path, NULL);
  int (*real)(int) = (int (*)(int))dlsym(RTLD_NEXT, "fsync");
  return real(fd);
}

int renameat2(int olddirfd, const char* oldpath, int newdirfd, const char* newpath,
              unsigned int flags) {
  record("rename", oldpath, newpath);
  int (*real)(int, const char*, int, const char*, unsigned int) =
      (int (*)(int, const char*, int, const char*, unsigned int))dlsym(RTLD_NEXT, "renameat2");
  return real(olddirfd, oldpath, newdirfd, newpath, flags);
}

int rename(const char* oldpath, const char* newpath) {
  record("rename", oldpath, newpath);
  int (*real)(const char*, const char*) =
      (int (*)(const char*, const char*))dlsym(RTLD_NEXT, "rename");
  return real(oldpath, newpath);
}
