# The two commands of the README: `make demo` and `make test`. Both install missing Debian
# packages (scripts/install-deps.sh), configure and build first.
PRESET ?= release
BUILD := build/$(PRESET)
JOBS ?= $(shell nproc)
DEMO_OUT ?= out/demo

.PHONY: all deps configure build test demo bench sanitize sanitize-long tsan fuzz format format-check clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake --preset $(PRESET) -Wno-dev >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# CTEST_ARGS: more ctest options (`make sanitize` leaves out the label `static`).
test: build
	@ctest --test-dir $(BUILD) -j $(JOBS) --output-on-failure $(CTEST_ARGS)

demo: build
	@QUELL=$(BUILD)/apps/quell/quell examples/cantilever/demo.sh $(DEMO_OUT)
	@$(BUILD)/apps/quell/quell run examples/five_dof/case.yaml -o $(DEMO_OUT)/five_dof

bench: build
	@cmake --build $(BUILD) -j $(JOBS) --target benchmarks
	@for b in $(BUILD)/bench/bench_*; do $$b; done

# The suite under AddressSanitizer + UndefinedBehaviorSanitizer with libstdc++'s assertions
# (build/debug: shared libraries at -Og with line tables, no Python extension, no benchmarks;
# .ci/run runs it after `make test`: docs/architecture.md, "Sanitizers in CI"). Every test that runs
# code but SANITIZE_LONG_TESTS; the label `static` is left out too: headers.compile_alone compiles
# the public headers and runs nothing (~5 CPU-minutes, the same verdict as in `make test`).
#
# SANITIZE_LONG_TESTS: the tests over 20 s under the sanitizers (2026-12-24, a quiet 2-core
# machine, where the median test takes 0.4 s), and the whole-system ones over 10 s (the CI run
# took 2395 s of its 40 minutes): whole-system repeats — D–K and μ on the arm models, pose
# sweeps, schedules and mode tracking of the arm, the moving loop, the fixed-point thesis designs,
# the FE 2L2JM against ANSYS, the demo, whole robust cases through the CLI, the identification and
# update examples, the thread stress test (`make tsan` runs it) — of kernels that shorter tests
# run sanitized. `make
# test` runs them in release, `make sanitize-long` sanitized (docs/architecture.md, "Sanitizers in
# CI").
SANITIZE_LONG_TESTS := \
  FiveDofMuDesign.HoldsOnTheFullPlantWhereTodaysDesignsFail \
  CliSweepTest.ScheduleRunsTheMovingArmOverTerrain \
  ModeTracking.HalvesAmbiguousStepsOfTheArm \
  FeasibleDesign.DelayMarginsHoldInSimulation \
  UpdateCliTest.TwoLinkExampleMeetsTheThesisFrequencies \
  CliSweepTest.ScheduleOverAPoseIsStableBetweenItsDesigns \
  MussvFrequency.LowerBoundOnlyAboveTheEnvelopeKeepsThePeaks \
  CliSweepMpiTest.RanksSendTheTrackedKindsOfAPoseSweep \
  CliTest.FiveDofArmTerrainSweepIsTheRunAtItsPose \
  CliSweepTest.PoseVariableGivesTheModesOfModalAtEachPose \
  CliTest.IdentificationExampleFindsTheTrueArmAndUpdatesTheModel \
  CliSweepTest.ReportDrawsTheTrackedModesAgainstThePoseInDegrees \
  FiveDofRobust.RollOffDesignIsNotRobustToThePayloadOrTheDelay \
  CliTest.ScheduleReportsTheDiskMarginsAtTheGridPoses \
  Threads.ConcurrentNewModulesGiveTheirSingleThreadedResults \
  TwoLinkRobust.MusynLowersPeakMuOfTheDesignModel \
  PoseSweep.EachPointIsTheStructurePlacedAtItsPose \
  FrozenPoseStability.TheScheduleKeepsTheTwoLinkStableBetweenItsPoints \
  FiveDofMuDesign.LighterMomentWeightKeepsRobustnessWithMoreReduction \
  FiveDofRobust.RollOffMarginOfModeFourByPolesAgreesWithMonteCarlo \
  CliSweepTest.RobustMarginsPerPointAreTheRunsOnes \
  CliTest.RunPosesAreTheModelRebuiltAtEachPose \
  TwoLinkMuDesign.HoldsOnTheFullPlantWhereTheNominalDesignFails \
  MovingLoop.TheScheduledControllerBeatsTheDesignAtTheStartAlongTheMove \
  FixedPointThesis.DesignsOnTheMegaInFloatQ15AndQ31 \
  AlignedModalPlants.KeepTheSignsOfTheRowsBetweenSmallSteps \
  TwoLink.AgreesWithThesisAnsysColumn \
  CliTest.DemoRunsWithRelativePaths \
  FiveDofRobust.FullPlantDesignIsNotRobustToAnyParameter \
  RobustStage.DampingMarginEqualsRobstabOfTheDirectModel \
  CliTest.RunWorstCaseGainEqualsWcgainOfTheSamePlant
empty :=
space := $(empty) $(empty)
SANITIZE_LONG := ^($(subst $(space),|,$(strip $(SANITIZE_LONG_TESTS))))
sanitize:
	@$(MAKE) --no-print-directory test PRESET=debug CTEST_ARGS="-LE static -E '$(SANITIZE_LONG)'"

sanitize-long:
	@$(MAKE) --no-print-directory test PRESET=debug CTEST_ARGS="-R '$(SANITIZE_LONG)'"

# The thread stress test under ThreadSanitizer (build/tsan; docs/architecture.md, "Threads").
tsan:
	@$(MAKE) --no-print-directory configure PRESET=tsan
	@cmake --build build/tsan -j $(JOBS) --target test_threads
	@OPENBLAS_NUM_THREADS=1 TSAN_OPTIONS="halt_on_error=1" build/tsan/tests/threads/test_threads

# Each reader's libFuzzer harness for FUZZ_SECONDS (build/fuzz; fuzz/README.md). Findings are
# left in build/fuzz/findings/NAME; a fixed one goes to fuzz/regressions/NAME (`make test`).
FUZZ_SECONDS ?= 60
fuzz:
	@$(MAKE) --no-print-directory configure PRESET=fuzz
	@cmake --build build/fuzz -j $(JOBS) --target fuzzers
	@fuzz/run.sh build/fuzz $(FUZZ_SECONDS)

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

format-check:
	@clang-format --dry-run --Werror $$(git ls-files '*.cpp' '*.hpp')

# The acceptance path of the Python package: a fresh venv, `pip install .`, pytest against the
# installed package (not the build tree); the CLI of $(BUILD) is the oracle of its comparisons.
.PHONY: python-check
python-check: build
	@QUELL_CLI=$(CURDIR)/$(BUILD)/apps/quell/quell scripts/python-check.sh

clean:
	@rm -rf build out
