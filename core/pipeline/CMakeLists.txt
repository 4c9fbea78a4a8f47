aerotri_core_module(pipeline
  SOURCES evaluation.cc truth.cc scene.cc stages.cc stage_adjust.cc report.cc report_html.cc run.cc run_stages.cc matching_inputs.cc feature_store.cc project_selection.cc
          settings.cc run_store.cc run_codec.cc run_comparison.cc export.cc checks.cc suggestions.cc
          measure_points.cc
  DEPENDS aerotri_measure aerotri_matching aerotri_selection aerotri_features aerotri_adjust aerotri_sfm aerotri_project aerotri_store aerotri_dem aerotri_camera
          aerotri_geo aerotri_util nlohmann_json::nlohmann_json)
