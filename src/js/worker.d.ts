import type { AimRequest, AimResult } from "./index.js";

export interface AimWorkerResult extends AimResult {
  /** Time the solve took inside the worker, ms. */
  solveMs: number;
}

export class AimWorker {
  constructor(options?: { module?: WebAssembly.Module; url?: URL | string });
  ready(): Promise<void>;
  aim(request: AimRequest, options?: { signal?: AbortSignal; supersede?: boolean }): Promise<AimWorkerResult>;
  cancel(): void;
  terminate(): void;
}
