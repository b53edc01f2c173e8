# The operator console. Three layers, each linkable alone (qBittorrent's core/GUI split):
#  - handover_console_session: the engine's worker thread and the store the GUI reads (no widgets);
#  - handover_console_widgets: the panes, each small and self-contained;
#  - handover-console: the window that lays the panes out, and its command line.
add_library(handover_console_session STATIC
  session/session_types.h
  session/session_store.cpp session/session_store.h
  session/frame_views.cpp session/frame_views.h
  session/engine_session.cpp session/engine_session.h
  session/session_config.cpp session/session_config.h
)
target_include_directories(handover_console_session PUBLIC ${CMAKE_SOURCE_DIR})
# handover_episode brings the episode sources (runner/episode_source.h) and vision perception.
target_link_libraries(handover_console_session PUBLIC handover_episode Qt6::Core Qt6::Gui ${OpenCV_LIBS})

add_library(handover_console_widgets STATIC
  widgets/plot_widget.cpp widgets/plot_widget.h
  widgets/tracking_error_plot.cpp widgets/tracking_error_plot.h
  widgets/force_plot.cpp widgets/force_plot.h
  widgets/camera_pane.cpp widgets/camera_pane.h
  widgets/parameters_pane.cpp widgets/parameters_pane.h
  widgets/phase_strip.cpp widgets/phase_strip.h
  widgets/log_pane.cpp widgets/log_pane.h
  widgets/task_panel.cpp widgets/task_panel.h
  widgets/connection_pane.cpp widgets/connection_pane.h
)
target_link_libraries(handover_console_widgets PUBLIC handover_console_session Qt6::Widgets)

add_library(handover_console_app STATIC
  app/main_window.cpp app/main_window.h
  app/window_panes.cpp app/window_panes.h
  app/window_actions.cpp app/window_actions.h
  app/window_settings.cpp app/window_settings.h
  app/console_options.cpp app/console_options.h
)
target_link_libraries(handover_console_app PUBLIC handover_console_widgets handover_voice)

add_executable(handover-console app/main.cpp)
target_link_libraries(handover-console PRIVATE handover_console_app)
target_link_libraries(handover-console PRIVATE handover_translations)
