// The report on the seed authors' own published runs (../shared/data/cfear_2024_all_p2d)
// reproduces their per-sequence figures, as listed in each run's *_eval.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cfear/study/study_report.h"
#include "test_data.h"

namespace fs = std::filesystem;

namespace {

// The authors' *_eval.csv: one row per job, by column name.
std::map<int, std::map<std::string, std::string>> readEvalCsv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::map<int, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream r(line);
    std::map<std::string, std::string> row;
    std::size_t c = 0;
    for (std::string cell; std::getline(r, cell, ',') && c < header.size(); ++c) {
      while (!cell.empty() && cell.front() == ' ') cell.erase(0, 1);
      row[header[c]] = cell;
    }
    rows[std::stoi(row.at("job nr"))] = row;
  }
  return rows;
}

}  // namespace

TEST(PublishedResults, ReportReproducesTheAuthorsPerSequenceDrift) {
  if (!cfear::test::haveData("cfear_2024_all_p2d"))
    GTEST_SKIP() << "../shared/data/cfear_2024_all_p2d is absent";
  std::vector<std::string> missing;
  const auto jobs =
      cfear::study::readResultsFolder(cfear::test::dataPath("cfear_2024_all_p2d"), missing);
  EXPECT_TRUE(missing.empty());
  ASSERT_EQ(jobs.size(), 24u + 8u + 1u);  // Boreas, MulRan, Oxford (data README)
  std::map<std::string, std::vector<double>> authors_means;
  std::size_t compared = 0;
  for (const auto& job : jobs) {
    const fs::path folder(job.folder);
    fs::path csv;
    for (const auto& item : fs::directory_iterator(folder.parent_path()))
      if (item.path().string().size() > 9 &&
          item.path().string().compare(item.path().string().size() - 9, 9, "_eval.csv") == 0)
        csv = item.path();
    ASSERT_FALSE(csv.empty()) << folder;
    const int job_nr = std::stoi(folder.filename().string().substr(4));  // job_N
    const auto rows = readEvalCsv(csv);
    ASSERT_TRUE(rows.count(job_nr)) << folder;
    const auto& row = rows.at(job_nr);
    SCOPED_TRACE(job.folder);
    EXPECT_EQ(job.sequence, row.at("sequence"));
    EXPECT_EQ(job.dataset, row.at("dataset"));
    EXPECT_EQ(job.poses, std::stoul(row.at("nr_frames")));
    // Their table prints five decimals: ours must round to the same figure.
    EXPECT_NEAR(job.drift.translation_percent, std::stod(row.at("Trans.err.(%)")), 0.6e-5);
    EXPECT_NEAR(job.drift.rotation_deg_per_100m, std::stod(row.at("Rot.err.(deg/100m)")), 0.6e-5);
    EXPECT_NEAR(job.errors.ate_rmse_m, std::stod(row.at("ATE(m)")), 0.6e-5);
    EXPECT_NEAR(job.errors.rpe_mean_m, std::stod(row.at("RPE(m)")), 0.6e-5);
    EXPECT_NEAR(job.median_ms, std::stod(row.at("full-est avg")), 1e-6);
    authors_means[job.dataset].push_back(std::stod(row.at("Trans.err.(%)")));
    ++compared;
  }
  EXPECT_EQ(compared, 33u);
  // The per-dataset mean over sequences is the mean of their per-sequence figures.
  for (const auto& row : cfear::study::summarise(jobs)) {
    double sum = 0;
    for (double v : authors_means.at(row.dataset)) sum += v;
    EXPECT_NEAR(row.drift_percent, sum / authors_means.at(row.dataset).size(), 1e-5) << row.dataset;
  }
}
