# The tests that take more than about 1.5 s each on the 2-core machine, labelled slow so that
# `ctest -LE slow` is a quick loop (README.md, "Tests"); the README's test command runs them all.
# Read by ctest (tests/CMakeLists.txt); ctest.slow_labels_name_tests checks every name exists.
# Only discovered GoogleTest tests here (a parameterized one with the "  # GetParam() = ..."
# that gtest_discover_tests adds to its name): ctest reads this file before the add_test() tests of
# tests/CMakeLists.txt, which carry their label there (FifthLaw.closed_loop_tests,
# scripts.identification_figures, slurm.array_campaign).
set(eodbench_slow_tests
  FiguresScript.RegeneratingWritesTheSameBytes
  FiguresScript.WithoutTablesOnlyTheBarChartsAreMissing
  FiguresScript.TheGainsFigureShowsTheProjectionBoundsFromTheTables
  SweepCli.MergedShardsEqualTheOneMachineRun
  ExitCodes.AFullDiskAtTheFiguresIsExit2WithTheDataComplete
  SmallFindings.InterruptedTablesLeavesNoEmptyTracesFolder
  SmallFindings.ResumeWithTracesSaysWhichRunsHaveNoneAndFiguresAreWorldReadable
  CompareCli.ReproducesASweepsSummary
  SweepCli.WritesEveryOutputAndTheSameBytesForAnyJobs
  SweepCli.ResumesAfterSigkillAtAnyMomentAndEndsByteIdentical
  SweepCli.ShardsRunAtOnceIntoOneFolder
  SweepCli.DropsATornJournalLineAndRecomputesOnlyThatRun
  Identification.RecoversKnownValuesFromSyntheticNumbers
  IdentifyCli.SameSeedSameReportsAndScenariosForOneOrTwoJobs
  PaperBaseline.RecoversKnownSharedGainsFromSyntheticNumbers
  PaperBaseline.ReproducesTheNumbersOfKnownPerJointGains
  PaperBaseline.SameResultForOneOrTwoJobs
  PaperLikePass.RunsTheFittedGainsOnEveryExperiment
  Interrupt.CtrlCLeavesNoHalfWrittenFile
  PluginCli.TablesRunTheTunedParametersOfTune
  ProtocolCli.TunesThePluginAndTheBuiltInsWithEqualBudgetsOnEveryProfile
  ProtocolCli.OneAndTwoJobsWriteTheSameSet
  ProtocolCli.TablesRunEachSectionWithItsOwnProfilesSet
  ModelLookup.DefaultInputsAreFoundFromAnyFolder
  ProvenanceCli.AFolderIsRefusedWhenAnythingItsRunsReadHasChanged
  ProvenanceCli.CompareRefusesToPairRunsOfDifferentScenariosUnderOneName
  HostileInput.AMillionRowReferenceTableIsReadInLinearTime
  OutputSchemas.ACampaignFolderAndItsComparisonValidate
  OutputSchemas.AShortIdentificationValidates
  "EveryFault/ContainedLaw.RunExitsTwoWithOneLineNamingTheLaw/Hangs  # GetParam() = Hangs"
  "EveryFault/ContainedLaw.SweepRecordsItsRowsCompletesAndAResumeKeepsThem/Throws  # GetParam() = Throws"
  "EveryFault/ContainedLaw.SweepRecordsItsRowsCompletesAndAResumeKeepsThem/Crashes  # GetParam() = Crashes"
  "EveryFault/ContainedLaw.SweepRecordsItsRowsCompletesAndAResumeKeepsThem/Exits  # GetParam() = Exits"
  "EveryFault/ContainedLaw.SweepRecordsItsRowsCompletesAndAResumeKeepsThem/Hangs  # GetParam() = Hangs"
  "EveryFault/ContainedLaw.ConformFailsTheThrowingCheckAndRunsNoCheckAfterIt/Hangs  # GetParam() = Hangs"
)
if(NOT EODBENCH_SLOW_TESTS_ONLY_LIST)
  foreach(name IN LISTS eodbench_slow_tests)
    set_tests_properties("${name}" PROPERTIES LABELS slow)
  endforeach()
endif()
