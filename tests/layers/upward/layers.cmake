# The fixture's layers: the method (features) below the evaluation, as the real build has them.
set(CFEAR_LAYERS cfear_method cfear_evaluation)
set(CFEAR_LAYER_cfear_method_FOLDERS . features)
set(CFEAR_LAYER_cfear_method_MAY_INCLUDE)
set(CFEAR_LAYER_cfear_evaluation_FOLDERS eval)
set(CFEAR_LAYER_cfear_evaluation_MAY_INCLUDE . features)
