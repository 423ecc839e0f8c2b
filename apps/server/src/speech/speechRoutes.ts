import type express from 'express';
import type { WebSocketServer } from 'ws';
import { speechEngineFromEnv } from './config.ts';
import type { SpeechEngine } from './engine.ts';
import { speechSocket } from './socket.ts';

/**
 * The server-side recogniser (issue 11): `GET /api/speech` says which engine is configured (the
 * voice tab offers it then), and the returned socket is routed at `/api/speech/ws`.
 */
export function mountSpeech(app: express.Express, engine: SpeechEngine | null = fromEnv()): WebSocketServer {
  app.get('/api/speech', (_req, res) => {
    res.json({ engine: engine?.name ?? null, sampleRate: 16000 });
  });
  return speechSocket(engine);
}

function fromEnv(): SpeechEngine | null {
  const { engine, error } = speechEngineFromEnv(process.env);
  if (error) process.stderr.write(`speech recognition is off: ${error}\n`);
  return engine;
}
