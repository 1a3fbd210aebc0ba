// The export worker: sampling, cycle finding and file encoding off the page's thread (export-jobs.ts).
import { jobError, runExportJob, type ExportJob } from './export-jobs.ts';

addEventListener('message', (e: MessageEvent<{ id: number; job: ExportJob }>) => {
  const { id, job } = e.data;
  try {
    postMessage({ id, reply: runExportJob(job) });
  } catch (err) {
    postMessage({ id, error: jobError(err) });
  }
});
