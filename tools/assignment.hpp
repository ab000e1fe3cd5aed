// labgrade's assignments (issue 14): an instructor's TOML file of tasks with points, fixed
// parameters and per-student variants drawn reproducibly from (seed, student, task). Read with
// toml++; checked against the chapters themselves (each chapter executable is asked whether it
// knows the scene and accepts every parameter value) before anything is graded or printed.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace lab {

using KeyValues = std::vector<std::pair<std::string, std::string>>;

struct Task {
  std::string name;
  double points = 0;
  std::string chapter, scene, size;  // size "" : the scene's own
  KeyValues set;                     // fixed parameters, in the file's order
  std::vector<std::pair<std::string, std::vector<std::string>>> vary;  // one value drawn per student
  // A program task: the file each student submits (e.g. "lab1.c"), built and run by labgrade run;
  // its picture is graded against the student's variant. frames / keys drive the program.
  std::string source, keys;
  int frames = 0;
};

struct Assignment {
  std::string path, name, seed;
  std::string roster;  // [assignment] roster = "students.csv": the path, made relative to the file's folder
  std::vector<Task> tasks;
  std::vector<std::string> warnings;  // what loadAssignment found doubtful, a line each (a vary list holding the default)
};

// Only the file's own checks (TOML, keys, types, names, sizes): no program is started. What
// the fuzz target feeds with arbitrary text.
Assignment parseAssignment(const std::string& text, const std::string& path);
// Reads and checks the file; the chapter executables are looked up in `binDir` and run on `jobs`
// workers (grade::parallelFor; 0: one per core), one per task. Throws
// std::invalid_argument with one line naming the file, the task and the problem.
Assignment loadAssignment(const std::string& path, const std::string& binDir, int jobs = 0);
// The parameters a student renders a task with: `set`, then one value of each `vary` list.
KeyValues parametersFor(const Assignment& a, const Task& t, const std::string& student);
// The command line a student runs: "primitives --headless --scene stipple --size 800x600
// --set factor=2 --set width=3 --screenshot stipple.png".
std::vector<std::string> commandFor(const Task& t, const KeyValues& params);
// A program task's goal: the same render without labels, into goal-<task>.png (not to hand in).
std::vector<std::string> goalCommandFor(const Task& t, const KeyValues& params);
// `labgrade gradescope-bundle FILE --out DIR`: Gradescope's setup.sh and run_autograder, the
// assignment file and the suite's source (from `sourceDir`), ready to zip and upload.
int cmdGradescopeBundle(const std::string& file, const std::string& out, const std::string& binDir, const std::string& sourceDir);
// `labgrade assignment FILE --student ID [--json]`.
// With a roster (rosterFile, else the assignment's own) `student` is an id on it or a name that
// matches exactly one of its students (their id is used, and said); allDir: every roster
// student's sheet, DIR/<id>.txt (.json with json), instead of one on stdout.
int cmdAssignment(const std::string& file, const std::string& student, bool json, const std::string& binDir,
                  const std::string& rosterFile = "", const std::string& allDir = "");

}  // namespace lab
