// `spinshot/worker`: aim in a module Web Worker, so the search never blocks rendering.
//
//   import { init } from "spinshot";
//   import { AimWorker } from "spinshot/worker";
//   await init();
//   const worker = new AimWorker();          // shares the compiled WebAssembly.Module
//   const result = await worker.aim(request); // latest wins: an older pending call rejects
//
// Calls supersede each other by default: while one request runs in the worker, only the
// newest waiting request is kept; the replaced ones reject with an AbortError, so a player
// dragging the target never queues stale work. Pass `{ supersede: false }` to queue instead,
// and `{ signal }` to cancel one call.

import { init, wasmModule } from "./index.js";

function abortError(message) {
  const e = new Error(message);
  e.name = "AbortError";
  return e;
}

export class AimWorker {
  #worker;
  #ready;
  #nextId = 1;
  #running = null; // { id, resolve, reject }
  #queue = []; // [{ id, request, resolve, reject }]
  #dead = null;

  /** @param {{ module?: WebAssembly.Module, url?: URL | string }} [options] */
  constructor(options = {}) {
    // The literal `new Worker(new URL(…, import.meta.url))` form lets bundlers (Vite,
    // webpack, Parcel) find and emit the worker script.
    this.#worker = options.url
      ? new Worker(options.url, { type: "module" })
      : new Worker(new URL("./aim-worker.js", import.meta.url), { type: "module" });
    this.#ready = new Promise((resolve, reject) => {
      this.#worker.onmessage = (e) => this.#onMessage(e.data, resolve, reject);
      this.#worker.onerror = (e) => {
        e.preventDefault?.();
        this.#fail(new Error(`spinshot worker error: ${e.message ?? "failed to load"}`));
        reject(this.#dead);
      };
    });
    const send = (module) => this.#worker.postMessage({ type: "init", module });
    const module = options.module ?? wasmModule();
    if (module) send(module);
    else init().then(send, (err) => this.#fail(err));
    // Keep an unobserved rejection from surfacing; calls observe it through `aim`.
    this.#ready.catch(() => {});
  }

  /** Resolves once the worker has initialised wasm. */
  ready() {
    return this.#ready;
  }

  /**
   * Aims in the worker. Resolves to the aim result (plus `solveMs`, the time the solve took
   * in the worker); rejects with an AbortError when superseded or cancelled, or with an Error
   * for invalid input or a worker failure.
   */
  aim(request, { signal, supersede = true } = {}) {
    if (this.#dead) return Promise.reject(this.#dead);
    return new Promise((resolve, reject) => {
      const job = { id: this.#nextId++, request, resolve, reject };
      if (signal) {
        if (signal.aborted) return reject(abortError("aim cancelled"));
        signal.addEventListener("abort", () => this.#cancel(job.id), { once: true });
      }
      if (supersede) {
        for (const old of this.#queue) old.reject(abortError("aim superseded by a newer request"));
        this.#queue = [];
        if (this.#running) {
          this.#running.reject(abortError("aim superseded by a newer request"));
          this.#running.superseded = true;
        }
      }
      this.#queue.push(job);
      this.#pump();
    });
  }

  /** Rejects every pending call with an AbortError. */
  cancel() {
    for (const job of this.#queue) job.reject(abortError("aim cancelled"));
    this.#queue = [];
    if (this.#running) {
      this.#running.reject(abortError("aim cancelled"));
      this.#running.superseded = true;
    }
  }

  /** Stops the worker; pending calls reject. */
  terminate() {
    this.#fail(abortError("worker terminated"));
    this.#worker.terminate();
  }

  #cancel(id) {
    const i = this.#queue.findIndex((j) => j.id === id);
    if (i >= 0) this.#queue.splice(i, 1)[0].reject(abortError("aim cancelled"));
    else if (this.#running?.id === id) {
      this.#running.reject(abortError("aim cancelled"));
      this.#running.superseded = true;
    }
  }

  #pump() {
    if (this.#running || this.#queue.length === 0 || this.#dead) return;
    const job = this.#queue.shift();
    this.#running = job;
    this.#ready.then(
      () => this.#worker.postMessage({ type: "aim", id: job.id, request: job.request }),
      () => {},
    );
  }

  #onMessage(msg, resolveReady, rejectReady) {
    if (msg.type === "ready") return resolveReady();
    if (msg.type === "fatal") {
      this.#fail(new Error(`spinshot worker: ${msg.error}`));
      return rejectReady(this.#dead);
    }
    if (msg.type !== "result") return;
    const job = this.#running;
    this.#running = null;
    if (job && job.id === msg.id && !job.superseded) {
      if (msg.error !== undefined) job.reject(new Error(msg.error));
      else job.resolve({ ...msg.result, solveMs: msg.ms });
    }
    this.#pump();
  }

  #fail(err) {
    if (this.#dead) return;
    this.#dead = err;
    if (this.#running) this.#running.reject(err);
    for (const job of this.#queue) job.reject(err);
    this.#running = null;
    this.#queue = [];
  }
}
