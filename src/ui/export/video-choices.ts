// The video formats the Export panel offers (encoded by video.ts, loaded only when first needed:
// mediabunny is most of its size). Which ones this browser can encode is asked at run time.
import type { VideoCodec } from 'mediabunny';

export interface VideoChoice { id: string; label: string; container: 'webm' | 'mp4'; codec: VideoCodec; ext: string; mime: string }

export const VIDEO_CHOICES: VideoChoice[] = [
  { id: 'webm-vp9', label: 'WebM video, VP9', container: 'webm', codec: 'vp9', ext: 'webm', mime: 'video/webm' },
  { id: 'webm-vp8', label: 'WebM video, VP8', container: 'webm', codec: 'vp8', ext: 'webm', mime: 'video/webm' },
  { id: 'webm-av1', label: 'WebM video, AV1', container: 'webm', codec: 'av1', ext: 'webm', mime: 'video/webm' },
  { id: 'mp4-avc', label: 'MP4 video, H.264', container: 'mp4', codec: 'avc', ext: 'mp4', mime: 'video/mp4' },
  { id: 'mp4-av1', label: 'MP4 video, AV1', container: 'mp4', codec: 'av1', ext: 'mp4', mime: 'video/mp4' },
];
