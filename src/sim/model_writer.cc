#include "src/sim/model_writer.h"

#include <stdlib.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <vector>

#include "src/sim/error.h"
#include "src/sim/model.h"
#include "src/sim/model_source.h"

namespace pg {
namespace {

struct Hook {
  std::mutex mutex;
  std::function<void(const ModelMjcf&)> write;
  std::atomic<bool> set{false};
  std::atomic<bool> done{false};
};
Hook& TheHook() {
  static Hook h;
  return h;
}

std::vector<char> Mjb(const mjModel* m) {
  std::vector<char> b(static_cast<std::size_t>(mj_sizeModel(m)));
  mj_saveModel(m, nullptr, b.data(), static_cast<int>(b.size()));
  return b;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// text that loads the same from any folder: no include, mesh, texture,
// height field or skin file
bool StandsAlone(const std::string& xml) {
  return xml.find("<include") == std::string::npos &&
         xml.find("file=") == std::string::npos;
}

// mj_saveLastXML of `m` into a temporary file, read back; MuJoCo's last
// XML must be m's source (the caller has just compiled it)
std::string SaveLastXml(const mjModel* m) {
  std::string tmp =
      (std::filesystem::temp_directory_path() / "pg_model_XXXXXX.xml").string();
  const int fd = mkstemps(tmp.data(), 4);
  if (fd < 0) throw Error("cannot write the model: no temporary file");
  close(fd);
  char err[1024] = "";
  const int ok = mj_saveLastXML(tmp.c_str(), m, err, sizeof(err));
  std::string xml = ok ? ReadAll(tmp) : "";
  std::filesystem::remove(tmp);
  if (!ok || xml.empty()) {
    throw Error(std::string("cannot write the model as MJCF: ") +
                (*err ? err : "mj_saveLastXML failed"));
  }
  return xml;
}

}  // namespace

ModelMjcf ModelXml(const mjModel* m) {
  const std::optional<ModelSource> s = FindModelSource(m);
  if (!s) {
    throw Error(
        "cannot write the model as MJCF: it was not loaded while a model "
        "was to be written (use LoadModelFile, LoadModelString, CopyModel)");
  }
  std::lock_guard<std::mutex> lock(ModelParseMutex());
  std::string err;
  std::unique_ptr<mjModel, ModelDeleter> fresh(CompileModelSource(*s, &err));
  if (!fresh) throw Error("cannot write the model as MJCF: " + err);
  const std::string text = s->path.empty() ? s->text : ReadAll(s->path);
  const bool self_contained =
      StandsAlone(text) && (s->path.empty() ? s->asset_dir.empty() : true);
  const std::vector<char> run = Mjb(m);
  if (self_contained && Mjb(fresh.get()) == run) return {text, true};
  ModelMjcf out{SaveLastXml(m), false};
  std::unique_ptr<mjModel, ModelDeleter> back(
      CompileModelSource(ModelSource{"", out.xml, "written", ""}, &err));
  out.exact = back && Mjb(back.get()) == run;
  return out;
}

void SetModelWriteHook(std::function<void(const ModelMjcf&)> hook) {
  Hook& h = TheHook();
  std::lock_guard<std::mutex> lock(h.mutex);
  h.set = static_cast<bool>(hook);
  h.done = false;
  h.write = std::move(hook);
  RecordModelSources(h.set);
}

bool ModelWriteDone() { return TheHook().done; }

void NoteModelStarted(const mjModel* m) {
  Hook& h = TheHook();
  if (!h.set) return;
  {
    std::lock_guard<std::mutex> lock(h.mutex);
    if (h.set && !h.done) {
      h.write(ModelXml(m));
      h.done = true;
    }
  }
  throw ModelWritten{};
}

}  // namespace pg
