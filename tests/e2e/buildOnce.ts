/** Build the app (normal and single-file) once before the end-to-end tests run against it. */
import { build } from 'vite';

export default async function setup(): Promise<void> {
  await build({ logLevel: 'warn' });
  await build({ logLevel: 'warn', mode: 'single' });
}
