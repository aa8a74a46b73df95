// Fuzzes the study file parser and planner (parseStudyText, planStudy) and the Slurm script
// made from what they accept. Refusals are cfear::Error; anything else escaping is a finding,
// as is a plan over its limits, a job folder that is not one path component under the output,
// or a script with a line that is neither a comment (#SBATCH) nor the exec line: a value of
// the study file that reached the shell.
#include <cstdint>
#include <string>

#include "cfear/error.h"
#include "cfear/study/cluster_submit.h"
#include "cfear/study/setting.h"
#include "cfear/study/study_plan.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cfear::study::StudyPlan plan;
  try {
    plan = cfear::study::planStudy(cfear::study::parseStudyText(text, "/nonexistent/fuzz.yaml"));
  } catch (const cfear::Error&) {
    return 0;  // refused, naming the file: expected
  }
  if (plan.settings.empty() ||
      plan.settings.size() > static_cast<std::size_t>(cfear::study::kMaxSettings))
    cfear::fuzz::fail("a plan of " + std::to_string(plan.settings.size()) + " settings");
  for (std::size_t s = 0; s < plan.settings.size(); ++s) {
    const std::string name = plan.settings[s].name();
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
        name.find('\0') != std::string::npos)
      cfear::fuzz::fail("setting folder name '" + name + "'");
  }
  std::string script;
  try {
    script = cfear::study::slurmScript(plan, "/opt/cfear/bin/cfear_study", {0});
  } catch (const cfear::Error&) {
    return 0;  // an output path sbatch cannot take: refused
  }
  std::size_t begin = 0;
  while (begin < script.size()) {
    const std::size_t end = script.find('\n', begin);
    const std::string line = script.substr(begin, end - begin);
    if (line.rfind("#", 0) != 0 && line.rfind("exec '", 0) != 0)
      cfear::fuzz::fail("a script line the shell would run: " + line + "\n---\n" + script);
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return 0;
}
