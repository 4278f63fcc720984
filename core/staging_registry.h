#pragma once
// The temporaries of atomic outputs (core/output_files.h) that are still being written, removed
// when the process is stopped by SIGINT, SIGTERM or SIGHUP. Process-wide by necessity: a signal
// handler can only reach global state. The handler uses only async-signal-safe calls.
#include <filesystem>

namespace skjump {

// Registers a temporary file or folder; returns its slot (-1 when the table is full: the path is
// then only swept by the next run). Installs the handlers on first use, where the signal still has
// its default action.
int RegisterStaging(const std::filesystem::path& path);
void UnregisterStaging(int slot);

// A child process writing a registered temporary (the ffmpeg encoder): killed by the handler
// before the temporaries are removed, so that it cannot create them again.
void RegisterChildProcess(int pid);
void UnregisterChildProcess(int pid);

// Removes a file or a folder tree with async-signal-safe calls only (also used by the handler).
void RemoveTreeSignalSafe(const char* path);

}  // namespace skjump
