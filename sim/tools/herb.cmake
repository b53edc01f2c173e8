# HERB's held-object SVM (003 §III-B.2): trained on simulator samples, saved in resources/vision.
add_executable(handover-train-held-object-svm ${CMAKE_CURRENT_LIST_DIR}/train_held_object_svm.cpp)
target_link_libraries(handover-train-held-object-svm PRIVATE handover_sim handover_vision_herb)
