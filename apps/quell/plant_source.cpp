// The plant options shared by `quell ss` and `quell transient` (CLI11), on the study module's
// model spec.
#include "plant_source.hpp"

namespace quell::cli {

void add_plant_source_options(CLI::App& command, PlantSource& plant) {
  command
      .add_option("MODAL_OR_STRUCTURE", plant.source,
                  "structure (.yaml), modal table (.csv) or CalculiX output (.dat)")
      ->required();
  command
      .add_option("--inputs", plant.inputs,
                  "[NAME=]DOF | torque(DOF,DOF) | base(ux|uy|uz) [:control|:disturbance] ...")
      ->required();
  command.add_option("--outputs", plant.outputs, "[NAME=]DOF[:disp|vel|acc][:abs|rel] ...")
      ->required();
  plant.zeta_option = command.add_option("--zeta", plant.zeta, "damping ratio of every mode")
                          ->capture_default_str();
  CLI::Option* per_mode =
      command.add_option("--zeta-per-mode", plant.zeta_per_mode, "z1,z2,...: one ratio per mode")
          ->delimiter(',');
  CLI::Option* rayleigh =
      command.add_option("--rayleigh", plant.rayleigh, "ALPHA,BETA: 2ζω = α + βω²")->delimiter(',');
  plant.zeta_option->excludes(per_mode)->excludes(rayleigh);
  per_mode->excludes(rayleigh);
  command
      .add_option("--modes", plant.modes,
                  "the lowest modes to keep (default: 20 for a structure, all of a table)")
      ->check(CLI::NonNegativeNumber);
  command.add_option("--dofs", plant.dofs,
                     "table/CalculiX DOFs NAME=SOURCE ...: SOURCE a CSV column or 'node N dof D'");
  command.add_option("--participation", plant.participation,
                     "table columns of participation factors DIRECTION=COLUMN, e.g. uy=gamma_uy");
  command.add_option("--pose", plant.pose,
                     "structure: joint values NAME=VALUE,... (angles in rad or with deg, "
                     "extensions in m), e.g. q2=30deg,q4=0.25");
  command.add_option("--free-joints", plant.free_joints,
                     "structure: the joint variables whose hinges are free, e.g. q2,q3 (the "
                     "others locked); none: all locked");
}

}  // namespace quell::cli
