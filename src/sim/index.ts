// The simulator's public surface: pure TypeScript, no DOM, runs unchanged in a browser, a worker and Node.
export { compile, withOverrides, JOINT_ROOT, JOINT_ACTUATED, JOINT_PASSIVE, type Model } from './model.ts';
export { createState, resetState, copyState, type State } from './state.ts';
export { compileGait, controllerFromDegrees, makeController, updateTargets, advanceController, contactRange, EVENT_NONE, EVENT_TOUCHDOWN, EVENT_LIFTOFF, type Controller } from './controller.ts';
export { updateKinematics } from './kinematics.ts';
export { forward, integrate, step } from './step.ts';
export { runTrial, TrialCancelled, type TrialOptions, type TrialResult } from './trial.ts';
export { centreOfMass, centreOfMassVelocity, kineticEnergy, potentialEnergy, angularMomentumAboutCom } from './metrics.ts';
export { hashState } from './hash.ts';
